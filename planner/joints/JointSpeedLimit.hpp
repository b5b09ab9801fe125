#pragma once
// The path speed the joints allow along a move: Yang & Red's correction by stretching trajectory
// time, done ahead in the planner instead of per cycle. Along a move the joints follow q(s), s the
// arc length, so at path speed v and path acceleration a
//   qdot_i = q'_i v,   qddot_i = q''_i v^2 + q'_i a,
// and with |a| <= A (the lookahead's path acceleration) every interval of the move's arc-length
// table gets the limit
//   v <= qd_max_i / |q'_i|   and   v^2 |q''_i| + |q'_i| A <= qdd_max_i.
//
// How q' and q'' are measured: each table interval is sampled at most max_spacing_mm apart (its ends
// included); at each sample q'(s) = J^-1 dx/ds (kinematics::joint_rates; dx/ds is the unit tangent and the
// tool's angular velocity per mm, a central difference of the orientation) and q'' is the central
// difference of q' over +-difference_mm. Two neighbouring samples whose joints (or q') differ from
// the trapezoid rule over their q' (or q'') by more than a tolerance are split in the middle until
// they agree (to 1e-6 absolute, or 0.1 % of the rate): a sharp peak (a near-singularity, where a wrist joint swings fast) is found, not
// stepped over. The largest |q'_i| and |q''_i| of a pair are widened by what they can grow to the
// middle between them (|q''_i| h/2, and half the step of q''_i), so a peak between samples is covered.
//
// IK is seeded continuously from the previous move's end (the first move from the zero seed, as the
// setpoints' IK is): the joints the limits are measured on are the ones the interpolator will give.
// Refused with a PathError naming the joint: a move whose start needs other joints than the last
// move's end (the first: than the start with the fixed orientation; the tool orientation jumps), a
// move that leaves the workspace or crosses a joint's
// travel, meets a singularity (joint_rates not ok, or a joint speed limit under min_speed_mm_s), or
// whose path acceleration alone needs more than a joint's acceleration (|q'_i| A > qdd_max_i: the
// machine's path acceleration is too high for this geometry; it is never lowered silently).

#include <Eigen/Geometry>
#include <vector>

#include "kinematics/Kinematics.hpp"
#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/joints/JointJunctionLimit.hpp"
#include "planner/trajectory/PathError.hpp"
#include "planner/limits/PathSpeedLimit.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"

namespace nurbsd::planner {

struct JointSpeedLimitOptions {
  double path_accel_mm_s2 = 0.0;  // A, > 0
  double max_spacing_mm = 0.5;    // between samples along an interval
  double difference_mm = 0.01;    // of the central differences
  double min_speed_mm_s = 1.0;    // a joint limit under this is a singularity, not a slow-down
};

class JointSpeedLimit {
 public:
  // Keeps a reference to kinematics. fixed_orientation: the tool's for moves without their own.
  // Throws std::invalid_argument for options that are not > 0.
  JointSpeedLimit(const kinematics::Kinematics& kinematics, const Eigen::Quaterniond& fixed_orientation,
                  const JointSpeedLimitOptions& options);

  // One entry per interval of table (as curve_speed_limits), for the move that follows the last
  // one given here. orientation: the move's own (null: the fixed one). line: its program line, for
  // the PathError this throws.
  std::vector<SpeedLimitInterval> limits(const ArcLengthTable& table, const RotationalInterpolation* orientation,
                                         int line);

  // The joints at the end of the last move (the seed of the next).
  const kinematics::JointVector& joints() const { return q_; }
  // q'(s) and q''(s) where the last move given to limits() starts and ends: what its junctions with
  // its neighbours are limited by (JointJunctionLimit).
  const JointRates& entry_rates() const { return entry_; }
  const JointRates& exit_rates() const { return exit_; }
  // The robot stands at q, where something else (a joint move, KRL PTP) took it: the next move starts there.
  void stand_at(const kinematics::JointVector& q) {
    q_ = q;
    started_ = true;
  }

 private:
  struct Sample {
    double u = 0.0;
    double s = 0.0;        // from the curve's start, mm
    kinematics::JointVector q;    // joints
    kinematics::JointVector dq;   // q', per mm
    kinematics::JointVector ddq;  // q'', per mm^2
  };
  struct Move;  // what one call to limits() works on
  struct Peaks {
    kinematics::JointVector dq, ddq;  // largest |q'_i|, |q''_i| over an interval
  };
  // Sample pairs whose joints or rates differ from what their derivatives predict by more than
  // these are split (at most kMaxDepth times: a joint that still jumps has an unbounded speed).
  static constexpr double kJointTolerance = 1e-6;  // rad or mm
  static constexpr double kRateTolerance = 1e-6;   // rad/mm or 1
  static constexpr double kRelativeTolerance = 1e-3;  // of the larger |q'_i| of the pair (times h for q)
  static constexpr int kMaxDepth = 24;
  // A split this deep whose middle leaves the travel or workspace is a swing through a singularity.
  static constexpr int kSwingDepth = 6;

  Eigen::Isometry3d pose(const Move& move, double u, double& s) const;
  // Joints at u seeded from seed, and q' there; throws PathError.
  void solve(const Move& move, double u, const kinematics::JointVector& seed, kinematics::JointVector& q, kinematics::JointVector& dq,
             double& s) const;
  Sample sample(const Move& move, double u, const kinematics::JointVector& seed) const;
  bool smooth(const Sample& a, const Sample& b) const;
  PathError jump_error(const Move& move, const Sample& a, const Sample& b) const;
  // What to report when the sample at u (after good) failed with failure.
  PathError failure_after(const Move& move, const Sample& good, double u, const PathError& failure) const;
  // Adds the peaks between a and b to peaks, splitting the pair until it is smooth.
  void cover(const Move& move, const Sample& a, const Sample& b, Peaks& peaks, int depth) const;
  double interval_limit(const Move& move, const kinematics::JointVector& peak_dq, const kinematics::JointVector& peak_ddq,
                        const Eigen::Vector3d& where) const;

  const kinematics::Kinematics* kinematics_;
  Eigen::Quaterniond fixed_orientation_;
  JointSpeedLimitOptions options_;
  kinematics::JointVector q_;
  JointRates entry_, exit_;
  bool started_ = false;  // q_ is the start or the end of a move (not the zero seed)
};

}  // namespace nurbsd::planner
