#include "OperatorSchedule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace nurbsd::plan {

namespace {

double parse_number(std::string_view text, const std::string& whole) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size())
    throw std::invalid_argument(fmt::format("--override-at {}: expected T:F (seconds:factor), e.g. 1.5:0.5", whole));
  return v;
}

}  // namespace

const char* name(OperatorAction::Kind kind) {
  switch (kind) {
    case OperatorAction::Kind::hold: return "hold";
    case OperatorAction::Kind::resume: return "resume";
    case OperatorAction::Kind::set_override: return "override";
    case OperatorAction::Kind::abort: return "abort";
  }
  return "?";
}

OperatorAction parse_override_at(const std::string& text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos)
    throw std::invalid_argument(fmt::format("--override-at {}: expected T:F (seconds:factor), e.g. 1.5:0.5", text));
  const std::string_view all(text);
  return {OperatorAction::Kind::set_override, parse_number(all.substr(0, colon), text),
          parse_number(all.substr(colon + 1), text)};
}

OperatorSchedule::OperatorSchedule(std::vector<OperatorAction> actions) : actions_(std::move(actions)) {
  for (const OperatorAction& a : actions_) {
    if (!std::isfinite(a.t) || a.t < 0.0)
      throw std::invalid_argument(fmt::format("--{}-at {}: expected a plan time >= 0 s", name(a.kind), a.t));
    if (a.kind == OperatorAction::Kind::set_override && !(a.factor >= 0.0 && a.factor <= 2.0))
      throw std::invalid_argument(fmt::format("--override-at {}:{}: expected a factor from 0 to 2", a.t, a.factor));
  }
  std::stable_sort(actions_.begin(), actions_.end(),
                   [](const OperatorAction& a, const OperatorAction& b) { return a.t < b.t; });
}

void OperatorSchedule::apply_due(planner::Trajectory& trajectory, std::vector<std::string>& refused,
                                 const std::function<bool()>& program_resume) {
  // The clock sums cycles: a time given to the microsecond is due at the cycle that lands on it.
  constexpr double slack_s = 1e-9;
  for (; next_ < actions_.size() && actions_[next_].t <= trajectory.time() + slack_s; ++next_) {
    const OperatorAction& a = actions_[next_];
    bool ok = false;
    switch (a.kind) {
      case OperatorAction::Kind::hold: ok = trajectory.hold(); break;
      case OperatorAction::Kind::resume: ok = (program_resume && program_resume()) || trajectory.resume(); break;
      case OperatorAction::Kind::set_override: ok = trajectory.set_override(a.factor); break;
      case OperatorAction::Kind::abort: ok = trajectory.abort(); break;
    }
    if (!ok)
      refused.push_back(fmt::format("{} at {:.3f} s (applied at {:.3f} s): the lookahead found no plan that keeps the "
                                    "limits from there; the motion went on as planned",
                                    name(a.kind), a.t, trajectory.time()));
  }
}

}  // namespace nurbsd::plan
