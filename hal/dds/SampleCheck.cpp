#include "hal/dds/SampleCheck.hpp"

#include <cmath>
#include <cstring>

#include <fmt/format.h>

namespace nurbsd::hal {

std::string text_problem(const char* field, const char* text, std::size_t max_chars) {
  if (text == nullptr) return fmt::format("{} is missing", field);
  const std::size_t length = strnlen(text, max_chars + 1);
  if (length > max_chars) return fmt::format("{} is longer than {} bytes", field, max_chars);
  for (std::size_t i = 0; i < length; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) return fmt::format("{} holds control character 0x{:02x} at byte {}", field, c, i);
  }
  return {};
}

std::string printable_text(const std::string& text, std::size_t max_chars) {
  std::string out = text.substr(0, max_chars);
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) c = ' ';
  }
  return out;
}

namespace {

std::string number_problem(const char* field, double value) {
  return std::isfinite(value) ? std::string{} : fmt::format("{} is not a finite number", field);
}

template <typename... Problems>
std::string first_of(Problems&&... problems) {
  std::string found;
  ((found.empty() ? void(found = std::move(problems)) : void()), ...);
  return found;
}

}  // namespace

std::string command_problem(const CommandSample& c) {
  return first_of(text_problem("machine", c.machine.c_str(), SampleLimits::machine_chars),
                  text_problem("verb", c.verb.c_str(), SampleLimits::verb_chars),
                  text_problem("argument", c.argument.c_str(), SampleLimits::argument_chars),
                  text_problem("client", c.client.c_str(), SampleLimits::client_chars));
}

std::string reply_problem(const ReplySample& r) {
  return first_of(text_problem("machine", r.machine.c_str(), SampleLimits::machine_chars),
                  text_problem("message", r.message.c_str(), SampleLimits::text_chars),
                  text_problem("sender", r.sender.c_str(), SampleLimits::sender_chars));
}

std::string status_problem(const StatusSample& s) {
  std::string found = first_of(
      text_problem("machine", s.machine.c_str(), SampleLimits::machine_chars),
      text_problem("state", s.state.c_str(), SampleLimits::verb_chars),
      text_problem("program", s.program.c_str(), SampleLimits::argument_chars),
      text_problem("error", s.error.c_str(), SampleLimits::text_chars),
      text_problem("homed", s.homed.c_str(), SampleLimits::joint_list_chars),
      text_problem("not_homed", s.not_homed.c_str(), SampleLimits::joint_list_chars), number_problem("progress", s.progress),
      number_problem("position[0]", s.position[0]), number_problem("position[1]", s.position[1]),
      number_problem("position[2]", s.position[2]), number_problem("feed_mm_s", s.feed_mm_s),
      number_problem("feed_override", s.feed_override), number_problem("max_cycle_us", s.max_cycle_us),
      text_problem("stop", s.stop.c_str(), SampleLimits::text_chars),
      text_problem("spindle_direction", s.spindle_direction.c_str(), SampleLimits::verb_chars),
      number_problem("spindle_commanded_rpm", s.spindle_commanded_rpm),
      number_problem("spindle_actual_rpm", s.spindle_actual_rpm), number_problem("spindle_override", s.spindle_override));
  if (!found.empty()) return found;
  if (s.joints.size() > SampleLimits::joints) return fmt::format("more than {} joints", SampleLimits::joints);
  for (std::size_t i = 0; i < s.joints.size(); ++i) {
    if (!std::isfinite(s.joints[i])) return fmt::format("joints[{}] is not a finite number", i);
  }
  return {};
}

}  // namespace nurbsd::hal
