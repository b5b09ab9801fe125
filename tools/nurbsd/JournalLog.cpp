#include "tools/nurbsd/JournalLog.hpp"

#include <cstdlib>
#include <memory>

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace nurbsd::daemon {

namespace {

// "<N>" with N the syslog priority of the message's level (sd-daemon(3)).
class SyslogPriorityFlag final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&, spdlog::memory_buf_t& dest) override {
    static constexpr char priorities[] = {'7', '7', '6', '4', '3', '2', '6'};  // trace .. critical, off
    const char text[] = {'<', priorities[static_cast<int>(msg.level)], '>'};
    dest.append(text, text + sizeof text);
  }
  std::unique_ptr<custom_flag_formatter> clone() const override { return std::make_unique<SyslogPriorityFlag>(); }
};

}  // namespace

void log_to_stdout_for_journald() {
  auto logger = std::make_shared<spdlog::logger>("nurbsd", std::make_shared<spdlog::sinks::stdout_sink_mt>());
  auto formatter = std::make_unique<spdlog::pattern_formatter>();
  if (std::getenv("JOURNAL_STREAM") != nullptr) {
    formatter->add_flag<SyslogPriorityFlag>('*').set_pattern("%*%v");
  } else {
    formatter->set_pattern("%Y-%m-%d %H:%M:%S.%e %l: %v");
  }
  logger->set_formatter(std::move(formatter));
  logger->flush_on(spdlog::level::trace);  // a pipe to journald or a test must see lines at once
  spdlog::set_default_logger(std::move(logger));
}

}  // namespace nurbsd::daemon
