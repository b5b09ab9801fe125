#include "tools/nurbsd/JogCommand.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include <fmt/format.h>

namespace nurbsd::daemon {

namespace {

std::vector<std::string_view> words(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    const std::size_t begin = i;
    while (i < text.size() && text[i] != ' ') ++i;
    if (i > begin) out.push_back(text.substr(begin, i - begin));
  }
  return out;
}

std::optional<double> number(std::string_view w) {
  double v = 0.0;
  if (!w.empty() && w.front() == '+') w.remove_prefix(1);
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
  if (ec != std::errc{} || end != w.data() + w.size()) return std::nullopt;
  return v;
}

}  // namespace

JogParse parse_jog(std::string_view argument) {
  const char* usage = "expected [base|tool] AXIS SPEED [DISTANCE]";
  std::vector<std::string_view> w = words(argument);
  JogCommand c;
  c.text = std::string(argument);
  if (!w.empty() && (w.front() == "base" || w.front() == "tool")) {
    c.frame = w.front() == "tool" ? JogCommand::Frame::tool : JogCommand::Frame::base;
    c.frame_given = true;
    w.erase(w.begin());
  }
  if (w.size() < 2 || w.size() > 3) return {std::nullopt, fmt::format("jog '{}': {}", argument, usage)};
  c.axis = std::string(w[0]);
  const auto speed = number(w[1]);
  if (!speed) return {std::nullopt, fmt::format("jog: speed '{}' is not a number ({})", w[1], usage)};
  if (!std::isfinite(*speed) || *speed == 0.0)
    return {std::nullopt, fmt::format("jog: speed {} must be a finite number other than 0", w[1])};
  c.speed = *speed;
  if (w.size() == 3) {
    const auto distance = number(w[2]);
    if (!distance) return {std::nullopt, fmt::format("jog: distance '{}' is not a number ({})", w[2], usage)};
    if (!std::isfinite(*distance) || *distance == 0.0)
      return {std::nullopt, fmt::format("jog: distance {} must be a finite number other than 0", w[2])};
    c.distance = *distance;
    c.speed = std::abs(c.speed);
  }
  return {std::move(c), {}};
}

}  // namespace nurbsd::daemon
