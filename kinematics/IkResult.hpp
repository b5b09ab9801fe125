#pragma once
// Outcome of one inverse-kinematics call. A plain value (no allocation) so the real-time path can
// return it; describe() makes the human-readable message off the real-time path.
#include <string>

namespace nurbsd::kinematics {

class Kinematics;

enum class IkStatus {
  ok,
  unreachable,    // no joint values reach the pose
  joint_limit,    // the solution continuous with the seed crosses `joint`'s travel limit
  not_converged,  // the numerical solver ran out of iterations
};

struct IkResult {
  IkStatus status = IkStatus::ok;
  int joint = -1;      // the offending joint for joint_limit
  double value = 0.0;  // its value (rad or mm) for joint_limit; the residual for not_converged
  explicit operator bool() const { return status == IkStatus::ok; }
};

// "joint 'joint_a5' would be at 131.2 deg, outside [-120, 120] deg", naming the joint.
std::string describe(const IkResult& result, const Kinematics& kinematics);

}  // namespace nurbsd::kinematics
