#include "interp/ProgramStops.hpp"

namespace nurbsd::interp {

const char* to_string(StopWait wait) {
  switch (wait) {
    case StopWait::none: return "none";
    case StopWait::operator_resume: return "operator resume";
    case StopWait::optional_stop: return "optional stop";
    case StopWait::spindle_at_speed: return "spindle at speed";
  }
  return "?";
}

std::uint64_t ProgramStops::add(ProgramStop stop) {
  stop.number = next_++;
  stops_.push_back(std::move(stop));
  return stops_.back().number;
}

std::optional<ProgramStop> ProgramStops::take(std::uint64_t number) {
  while (!stops_.empty() && stops_.front().number < number) stops_.pop_front();
  if (stops_.empty() || stops_.front().number != number) return std::nullopt;
  ProgramStop stop = std::move(stops_.front());
  stops_.pop_front();
  return stop;
}

}  // namespace nurbsd::interp
