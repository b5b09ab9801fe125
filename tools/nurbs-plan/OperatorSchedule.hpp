#pragma once
// The operator actions of one offline run (--hold-at, --resume-at, --override-at, --abort-at), in
// plan-time seconds, replayed on a Trajectory as the daemon's planning thread applies them: each
// at the first cycle whose interpolator time has reached it.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "planner/trajectory/Trajectory.hpp"

namespace nurbsd::plan {

struct OperatorAction {
  enum class Kind { hold, resume, set_override, abort };
  Kind kind = Kind::hold;
  double t = 0.0;       // s of plan time, >= 0
  double factor = 1.0;  // set_override: 0..2
};

const char* name(OperatorAction::Kind kind);

// "T:F" of --override-at. Throws std::invalid_argument naming the option and what was expected.
OperatorAction parse_override_at(const std::string& text);

class OperatorSchedule {
 public:
  // Sorted by time (stable: actions given for one time run in the order given). Throws
  // std::invalid_argument on a negative or non-finite time or an override outside 0..2.
  explicit OperatorSchedule(std::vector<OperatorAction> actions);

  // Applies every action due at the trajectory's time; what the lookahead refused goes to refused. A
  // resume first asks program_resume (a program stop that waits for the operator), then the lookahead.
  void apply_due(planner::Trajectory& trajectory, std::vector<std::string>& refused,
                 const std::function<bool()>& program_resume = {});
  bool done() const { return next_ == actions_.size(); }
  bool empty() const { return actions_.empty(); }

 private:
  std::vector<OperatorAction> actions_;
  std::size_t next_ = 0;
};

}  // namespace nurbsd::plan
