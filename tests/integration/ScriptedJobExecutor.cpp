#include "tests/integration/ScriptedJobExecutor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

namespace nurbsd::daemon::test {

namespace {

constexpr std::string_view fault_marker = "(scripted-fault: ";

}  // namespace

ExecutorResult ScriptedJobExecutor::load(const ProgramText& program) {
  std::vector<Line> lines;
  std::int32_t number = 0;
  std::istringstream text(program.text);
  for (std::string line; std::getline(text, line);) {
    ++number;
    for (std::size_t col = 0; col < line.size(); ++col) {
      const auto c = static_cast<unsigned char>(line[col]);
      if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
        return ExecutorResult::failure(fmt::format("{}:{}:{}: control character 0x{:02x}: not a program text",
                                                   program.name, number, col + 1, c));
      }
    }
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    Line parsed{number, {}};
    if (const auto at = line.find(fault_marker); at != std::string::npos) {
      const auto end = line.find(')', at);
      parsed.fault = line.substr(at + fault_marker.size(), end == std::string::npos ? end : end - at - fault_marker.size());
    }
    lines.push_back(std::move(parsed));
  }
  if (lines.empty()) return ExecutorResult::failure(fmt::format("{}: empty program", program.name));
  lines_ = std::move(lines);
  phase_ = Phase::loaded;
  lines_done_ = 0.0;
  finished_ = false;
  return ExecutorResult::success();
}

ExecutorResult ScriptedJobExecutor::start() {
  if (phase_ != Phase::loaded) return ExecutorResult::failure("scripted executor: nothing loaded");
  phase_ = Phase::running;
  lines_done_ = 0.0;
  last_advance_ = Clock::now();
  return ExecutorResult::success();
}

ExecutorResult ScriptedJobExecutor::pause() {
  advance();
  if (phase_ != Phase::running) return ExecutorResult::failure("scripted executor: not running");
  phase_ = Phase::paused;
  return ExecutorResult::success();
}

ExecutorResult ScriptedJobExecutor::resume() {
  if (phase_ != Phase::paused) return ExecutorResult::failure("scripted executor: not paused");
  phase_ = Phase::running;
  last_advance_ = Clock::now();
  return ExecutorResult::success();
}

ExecutorResult ScriptedJobExecutor::abort() {
  advance();
  phase_ = Phase::stopped;
  return ExecutorResult::success();
}

ExecutorResult ScriptedJobExecutor::set_feed_override(double factor) {
  advance();
  override_ = factor;
  return ExecutorResult::success();
}

ExecutorResult ScriptedJobExecutor::reset() {
  fault_.clear();
  lines_.clear();
  phase_ = Phase::empty;
  lines_done_ = 0.0;
  finished_ = false;
  return ExecutorResult::success();
}

void ScriptedJobExecutor::advance() {
  if (phase_ != Phase::running) return;
  const auto now = Clock::now();
  const double elapsed_lines = std::chrono::duration<double>(now - last_advance_) / per_line_;
  last_advance_ = now;
  const double before = lines_done_;
  lines_done_ = std::min(lines_done_ + elapsed_lines * override_, static_cast<double>(lines_.size()));
  // A fault line faults as soon as the job reaches it.
  for (auto i = static_cast<std::size_t>(before); i < lines_.size() && static_cast<double>(i) <= lines_done_; ++i) {
    if (!lines_[i].fault.empty()) {
      fault_ = fmt::format("line {}: {}", lines_[i].number, lines_[i].fault);
      lines_done_ = static_cast<double>(i);
      phase_ = Phase::stopped;
      return;
    }
  }
  if (lines_done_ >= static_cast<double>(lines_.size())) {
    phase_ = Phase::stopped;
    finished_ = true;
  }
}

void ScriptedJobExecutor::poll(ExecutorSnapshot& snapshot) {
  advance();
  snapshot = {};
  if (!lines_.empty()) {
    const auto count = static_cast<double>(lines_.size());
    snapshot.progress = lines_done_ / count;
    const auto index = std::min(static_cast<std::size_t>(lines_done_), lines_.size() - 1);
    snapshot.line = phase_ == Phase::loaded ? 0 : lines_[index].number;
  }
  snapshot.finished = finished_;
  snapshot.fault = fault_;
}

void ScriptedJobExecutor::shutdown() {
  advance();
  phase_ = Phase::stopped;
}

}  // namespace nurbsd::daemon::test
