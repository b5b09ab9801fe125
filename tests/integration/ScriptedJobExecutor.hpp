#pragma once
// A stand-in for the motion pipeline, for testing the daemon frame only: it moves nothing.
// A program is its non-blank lines; a running job advances through them at a fixed time per
// line (scaled by the feed override). A line "(scripted-fault: TEXT)" makes the job fault with
// TEXT when reached. Empty programs and text with control characters are refused.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "tools/nurbsd/JobExecutor.hpp"

namespace nurbsd::daemon::test {

class ScriptedJobExecutor final : public JobExecutor {
 public:
  explicit ScriptedJobExecutor(std::chrono::milliseconds per_line) : per_line_(per_line) {}

  ExecutorResult load(const ProgramText& program) override;
  ExecutorResult start() override;
  ExecutorResult pause() override;
  ExecutorResult resume() override;
  ExecutorResult abort() override;
  ExecutorResult set_feed_override(double factor) override;
  ExecutorResult reset() override;
  void poll(ExecutorSnapshot& snapshot) override;
  void shutdown() override;

 private:
  using Clock = std::chrono::steady_clock;
  enum class Phase { empty, loaded, running, paused, stopped };
  struct Line {
    std::int32_t number;
    std::string fault;  // the scripted fault on this line, if any
  };

  void advance();

  std::chrono::milliseconds per_line_;
  std::vector<Line> lines_;
  Phase phase_ = Phase::empty;
  double lines_done_ = 0.0;
  Clock::time_point last_advance_{};
  double override_ = 1.0;
  std::string fault_;
  bool finished_ = false;
};

}  // namespace nurbsd::daemon::test
