// Joint moves (KRL PTP) through the trajectory, the program's orientation speed limit in PathPlanner,
// and the path-relative orientation of $CIRC_TYPE #PATH: against closed forms written out here.

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <numbers>
#include <optional>

#include "ListSource.hpp"
#include "planner/geometry/CircularArc.hpp"
#include "planner/joints/JointMove.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/orientation/PathRelativeOrientation.hpp"
#include "planner/trajectory/Trajectory.hpp"

namespace nurbsd::planner {
namespace {

using Eigen::Vector3d;
constexpr double pi = std::numbers::pi;

std::vector<kinematics::JointLimit> two_joints() {
  // name, type, travel, speed (rad/s), acceleration (rad/s^2)
  return {{"a", kinematics::JointType::revolute, -INFINITY, INFINITY, 2.0, 10.0},
          {"b", kinematics::JointType::revolute, -INFINITY, INFINITY, 1.0, 20.0}};
}

kinematics::JointVector joints(double a, double b) {
  kinematics::JointVector q(2);
  q << a, b;
  return q;
}

TEST(JointMove, VirtualLengthMapsThePathLimitsOntoTheSlowestJoint) {
  const auto limits = two_joints();
  JointMoveInput in;
  in.joints = limits;
  in.velocity_share[1] = 0.5;
  in.accel_share[1] = 0.5;
  in.path.max_feed_mm_s = 250, in.path.max_accel_mm_s2 = 1000;
  // Joint a: 1 rad * max(250 / 2, 1000 / 10) = 125; joint b: 0.5 rad * max(250 / 0.5, 1000 / 10) = 250.
  EXPECT_DOUBLE_EQ(joint_move_length({joints(0, 0), joints(1, -0.5)}, in), 250.0);
  in.velocity_share[1] = 1.5;
  EXPECT_THROW(joint_move_length({joints(0, 0), joints(1, -0.5)}, in), std::invalid_argument);
  in.velocity_share[1] = 1.0;
  auto unlimited = limits;
  unlimited[0].max_accel = INFINITY;
  in.joints = unlimited;
  EXPECT_THROW(joint_move_length({joints(0, 0), joints(1, -0.5)}, in), std::invalid_argument);
  EXPECT_DOUBLE_EQ(joint_move_length({joints(0, 0), joints(0, -0.5)}, in), 0.5 * 250.0) << "a joint that stays needs no limit";
}

// The setpoints, with a joint move's joints taken while its segment is alive.
struct Cycle {
  PathSetpoint sp;
  std::optional<kinematics::JointVector> q;
};
std::vector<Cycle> run(ListSource& source, const MotionLimits& limits) {
  PathPlannerOptions o;
  o.limits = limits;
  Trajectory trajectory(source, o, Vector3d::Zero());
  std::vector<Cycle> out;
  PathSetpoint sp;
  while (trajectory.next(sp)) {
    Cycle c{sp, std::nullopt};
    if (sp.joint_move) sp.joint_move->at(sp.fraction, c.q.emplace());
    c.sp.joint_move = nullptr, c.sp.curve = nullptr;  // not valid past this step
    out.push_back(c);
  }
  return out;
}

TEST(JointMove, RunsRestToRestWithEveryJointInsideItsShare) {
  MotionLimits l;  // 1 kHz, 250 mm/s, 1500 mm/s^2, 50000 mm/s^3
  const auto limits = two_joints();
  JointMove jm{joints(0, 0), joints(1, -0.5)};
  JointMoveInput in;
  in.joints = limits;
  in.path = l;
  const double length = joint_move_length(jm, in);
  ListSource source;
  source.move(std::make_unique<Line>(Vector3d(0, 0, 0), Vector3d(20, 0, 0)), 100, false, 1);
  source.move(std::make_unique<Line>(Vector3d(20, 0, 0), Vector3d(20 + length, 0, 0)), 0, false, 2).joint_move =
      std::make_unique<JointMove>(jm);
  source.move(std::make_unique<Line>(Vector3d(20, 0, 0), Vector3d(40, 0, 0)), 100, false, 3);
  const auto cycles = run(source, l);
  std::vector<kinematics::JointVector> q;
  double slowest_at_ends = 0, worst_v = 0, worst_a = 0;
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    const PathSetpoint& sp = cycles[i].sp;
    EXPECT_EQ(cycles[i].q.has_value(), sp.line == 2);
    if (sp.line != 2) continue;
    q.push_back(*cycles[i].q);
    if (q.size() == 1 || cycles[i + 1].sp.line != 2) slowest_at_ends = std::max(slowest_at_ends, sp.path.v);
  }
  ASSERT_GT(q.size(), 100u);
  for (std::size_t i = 2; i < q.size(); ++i)
    for (int j = 0; j < 2; ++j) {
      worst_v = std::max(worst_v, std::abs(q[i][j] - q[i - 1][j]) / l.cycle_s / limits[std::size_t(j)].max_velocity);
      worst_a = std::max(worst_a, std::abs(q[i][j] - 2 * q[i - 1][j] + q[i - 2][j]) / (l.cycle_s * l.cycle_s) /
                                      limits[std::size_t(j)].max_accel);
    }
  // At rest at both ends: within one cycle of the jerk-limited start and stop.
  EXPECT_LT(slowest_at_ends, 0.5 * l.max_jerk_mm_s3 * l.cycle_s * l.cycle_s * 8);
  EXPECT_LE(worst_v, 1 + 1e-9);
  EXPECT_LE(worst_a, 1 + 1e-6);
  // Joint a's acceleration binds: L = max(1 * max(250 / 2, 1500 / 10), 0.5 * max(250 / 1, 1500 / 20)) = 150.
  EXPECT_NEAR(length, 150.0, 1e-12);
  EXPECT_GT(worst_a, 0.999) << "the slowest joint's share binds";
  // The last cycle inside the move is within one cycle of its end, at rest.
  EXPECT_LT((q.back() - jm.target).norm(), 1e-6);
}

TEST(PathPlanner, TheProgramsOrientationSpeedLimitsTheFeed) {
  // FULL_POSE turning 1 rad over 10 mm at 0.5 rad/s: at most 5 mm/s.
  ListSource source;
  PathItem& it = source.move(std::make_unique<Line>(Vector3d(0, 0, 0), Vector3d(10, 0, 0)), 100, false, 1);
  RotationalInterpolationInput in;
  in.mode = OrientationMode::full_pose;
  in.target = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Vector3d::UnitZ()));
  in.path_length_mm = 10.0;
  it.orientation = make_rotational_interpolation(in, *it.curve);
  it.max_orientation_speed_rad_s = 0.5;
  double peak_v = 0, peak_w = 0;
  for (const Cycle& c : run(source, MotionLimits{}))
    peak_v = std::max(peak_v, c.sp.path.v), peak_w = std::max(peak_w, c.sp.angular_speed_rad_s);
  EXPECT_NEAR(peak_v, 5.0, 1e-9);
  EXPECT_LE(peak_w, 0.5 * (1 + 1e-12));
}

TEST(PathRelativeOrientation, KeepsTheToolsAttitudeToTheCircleAndEndsOnTheTarget) {
  // A quarter circle of radius 10 about +Z from (10, 0, 0) to (0, 10, 0).
  const CircularArc arc({10, 0, 0}, {0, 10, 0}, {0, 0, 0}, Vector3d::UnitZ(), ArcDirection::counter_clockwise);
  const double length = 10 * pi / 2;
  const CircleTurn turn = circle_turn(arc, length);
  EXPECT_LT((turn.axis - Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_NEAR(turn.angle, pi / 2, 1e-12);
  RotationalInterpolationInput in;
  in.start = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vector3d::UnitX()));
  in.path_length_mm = length;
  in.mode = OrientationMode::fixed_orient;
  const auto fixed = make_path_relative_orientation(in, arc);
  for (double f : {0.0, 0.25, 0.6, 1.0}) {
    const Eigen::Quaterniond expected = Eigen::AngleAxisd(pi / 2 * f, Vector3d::UnitZ()) * in.start;
    EXPECT_LT(fixed->orientation(f, {}).angularDistance(expected), 1e-12) << f;
    EXPECT_NEAR(fixed->angular_rate(f, {}), (pi / 2) / length, 1e-12);
  }
  in.mode = OrientationMode::full_pose;
  in.target = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(1, 1, 0).normalized()));
  const auto full = make_path_relative_orientation(in, arc);
  EXPECT_LT(full->orientation(0, {}).angularDistance(in.start), 1e-12);
  EXPECT_LT(full->orientation(1, {}).angularDistance(in.target), 1e-12);
  // The rate bounds the turn between nearby fractions.
  for (double f = 0; f < 1; f += 0.01) {
    const double h = 1e-6;
    const double fd = full->orientation(f + h, {}).angularDistance(full->orientation(f, {})) / (h * length);
    EXPECT_LE(fd, full->angular_rate(f, {}) * (1 + 1e-6));
  }
}

}  // namespace
}  // namespace nurbsd::planner
