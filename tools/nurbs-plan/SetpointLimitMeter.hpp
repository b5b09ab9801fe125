#pragma once
// What the setpoints do, measured as a scope on the drives would: every joint's speed, acceleration
// and jerk (a robot's joints; a gantry's X, Y and Z axes, which its motors follow by a sign and an
// offset) from the first, second and third differences of
// consecutive setpoints at the cycle period T; the path speed against the feed times the override,
// and the path acceleration and jerk from the differences of the path length; the chord error
// (ChordErrorMeter). Each is read as a ratio to its limit; the worst of each kind is kept with the
// program line and time of the setpoint where it was measured.
//
// A ratio above 1 is an excess only when the excess is beyond rounding: more than 1e-9 of the limit
// (the lookahead's own slack in its speed comparisons) and more than the k-th difference of the
// positions' rounding can make of it, 2^k e / T^k with e = 64 ulp of the coordinate's magnitude (a
// curve's evaluation, the parameter predictor and the inverse kinematics each round by a few ulp).

#include <map>
#include <string>

#include "ChordErrorMeter.hpp"
#include "kinematics/MachineKinematics.hpp"
#include "planner/limits/MotionLimits.hpp"
#include "planner/trajectory/PathInterpolator.hpp"

namespace nurbsd::plan {

struct LimitReading {
  double ratio = 0.0;  // worst measured value / limit
  double value = 0.0;  // measured there, in the user's units (deg or mm, per s^k)
  double limit = 0.0;  // in the same units
  double noise = 0.0;  // what rounding alone can give there, same units
  int line = 0;        // program line of the setpoint
  double t = 0.0;      // its time, s
  std::string unit;    // of value and limit, e.g. "deg/s^2"
  bool joint = false;  // a joint's (a robot's joint, a gantry's motor) rather than the path's
  bool exceeded() const { return value - limit > 1e-9 * limit + noise; }
};

class SetpointLimitMeter {
 public:
  // Keeps a reference to machine. limits: the plan's (cycle, tolerance, path and axis limits).
  SetpointLimitMeter(const kinematics::MachineKinematics& machine, const planner::MotionLimits& limits);

  // The operator's feed override from the next setpoint on. While the motion slows from a higher
  // factor to a lower one, the higher one still bounds it.
  void set_override(double factor);
  // The next setpoint. Throws std::runtime_error when the kinematics cannot reach it.
  void add(const planner::PathSetpoint& sp);

  // Kind ("joint_a6 acceleration", "path speed", "chord error", ...) -> its worst reading; every
  // kind the machine limits is there, measured or not.
  const std::map<std::string, LimitReading>& readings() const { return readings_; }
  // The exceeded kind with the largest ratio, or readings().end(); among the path's kinds only when
  // not joints (a plan made without the joints' limits, to compare).
  std::map<std::string, LimitReading>::const_iterator worst_exceeded(bool joints = true) const;
  double max_chord_error() const { return chord_.max_error(); }

 private:
  void note(LimitReading& r, double value, double limit, double noise, const planner::PathSetpoint& sp);

  const kinematics::MachineKinematics* machine_;
  planner::MotionLimits limits_;
  std::map<std::string, LimitReading> readings_;
  // Per joint: its three readings (null where it has no such limit), in the map above.
  struct JointReadings {
    LimitReading *speed, *accel, *jerk;
    double scale;  // internal unit -> user unit (rad -> deg)
  };
  std::vector<JointReadings> joints_;
  LimitReading *path_speed_, *path_accel_, *path_jerk_, *chord_error_;
  ChordErrorMeter chord_;
  // The last four setpoints, newest at index 3 once there are four.
  std::vector<kinematics::JointVector> q_;
  std::vector<double> s_;
  std::vector<double> feed_;
  kinematics::JointVector seed_;
  bool cartesian_ = false;  // a gantry: its X, Y, Z axes are measured
  std::size_t count_ = 0;
  double override_ = 1.0, allowed_override_ = 1.0;
};

}  // namespace nurbsd::plan
