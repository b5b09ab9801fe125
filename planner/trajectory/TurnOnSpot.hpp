#pragma once
// A move that only turns the tool (KRL LIN to the same point with new A B C, the tool X brought onto the
// tangent where an X_TANGENT_POSE motion starts): one rotation about a fixed axis (ScrewOrientation)
// at a fixed point, rest to rest. Like a joint move it is planned as a virtual line whose path fraction
// is the rotation's, of length
//   L = theta * A / alpha     (A the path acceleration, alpha the orientation acceleration limit),
// so the path's acceleration maps exactly onto alpha; the orientation speed limit (the move's
// max_orientation_speed_rad_s and the machine's) bounds it as on any move (omega = theta / L * v), and so
// does the path speed V (omega <= V alpha / A), and the path jerk maps onto J alpha / A. A robot's
// joints bound it too (JointSpeedLimit, on the same fixed point). A shorter L would let the path
// acceleration exceed alpha, a longer one lowers both the speed and acceleration it can reach: this L
// is the fastest that keeps both.

#include <Eigen/Geometry>

#include "planner/limits/MotionLimits.hpp"
#include "planner/trajectory/PathSource.hpp"

namespace nurbsd::planner {

struct TurnOnSpotInput {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // machine coordinates, mm
  Eigen::Quaterniond from = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond to = Eigen::Quaterniond::Identity();
  double max_speed_rad_s = 0.0;   // omega; +inf: the machine's and the joints' only
  double max_accel_rad_s2 = 0.0;  // alpha, finite
  MotionLimits path;              // A (and V, J) of the planner
  int line = 0;
};

// Turns smaller than this are no turn (rad): the joints' own continuity check is 1e-6 rad.
constexpr double kMinTurnRad = 1e-7;

// L above, mm. Throws std::invalid_argument unless alpha is finite and > 0.
double turn_on_spot_length(double angle_rad, double max_accel_rad_s2, const MotionLimits& path);

// The PathItem of the turn (exact stop, no blend). Throws std::invalid_argument as turn_on_spot_length,
// and for a turn under kMinTurnRad.
PathItem make_turn_on_spot(const TurnOnSpotInput& in);

}  // namespace nurbsd::planner
