// JointSpeedLimit against closed forms: a gantry (q = the point, so q' is the tangent and q'' the
// curvature vector) and the KR6 on a circle about joint 1's axis (q1' = 1/r, and joint 6 turns back
// by as much to keep the tool pointing down, the rest stand still); and its refusals.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "ExpectThrowWith.hpp"
#include "kinematics/GantryXyz.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "planner/geometry/CircularArc.hpp"
#include "planner/joints/JointSpeedLimit.hpp"
#include "planner/geometry/Line.hpp"

namespace nurbsd::planner {
namespace {

using Eigen::Vector3d;
constexpr double pi = std::numbers::pi;
const Eigen::Quaterniond kDown(Eigen::AngleAxisd(pi, Vector3d::UnitY()));

kinematics::GantryXyz gantry() {
  std::vector<kinematics::JointLimit> joints;
  const double v[3] = {300, 200, 100}, a[3] = {3000, 2500, 2000};
  const char* names[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) joints.push_back({names[i], kinematics::JointType::linear, -300, 300, v[i], a[i]});
  return kinematics::GantryXyz(joints, {{0, 1, 0}, {1, 1, 0}, {2, 1, 0}});
}

const kinematics::MachineKinematics& kr6() {
  static const kinematics::MachineKinematics m = machine::load_machine_kinematics(std::string(NURBSD_SOURCE_DIR) + "/machines/kr6r900.toml");
  return m;
}

// Where the limit of an interval applies: its s range.
double interval_start(const std::vector<SpeedLimitInterval>& limits, std::size_t k) {
  return k == 0 ? 0.0 : limits[k - 1].s_end;
}

TEST(JointSpeedLimit, GantryLineIsTheAxisSpeedOverTheTangentShare) {
  const kinematics::GantryXyz g = gantry();
  JointSpeedLimit limit(g, Eigen::Quaterniond::Identity(), {1000.0});
  const Line line({0, 0, 0}, {30, 40, 0});  // tangent (0.6, 0.8, 0)
  const ArcLengthTable table(line);
  const auto limits = limit.limits(table, nullptr, 7);
  ASSERT_EQ(limits.size(), table.intervals().size());
  for (const SpeedLimitInterval& in : limits) EXPECT_NEAR(in.v_max, std::min(300 / 0.6, 200 / 0.8), 1e-9);
  EXPECT_NEAR(limits.back().s_end, 50.0, 1e-12);
  EXPECT_NEAR(limit.joints()[0], 30.0, 1e-12);  // the next move starts from here
  EXPECT_NEAR(limit.joints()[1], 40.0, 1e-12);
}

// On an arc of radius R in XY at angle th: |q'| = (|sin th|, |cos th|, 0), |q''| = (|cos th|, |sin th|, 0) / R.
double gantry_arc_limit_at(double th, double R, double A) {
  const double v[2] = {300, 200}, a[2] = {3000, 2500};
  const double d1[2] = {std::abs(std::sin(th)), std::abs(std::cos(th))};
  const double d2[2] = {std::abs(std::cos(th)) / R, std::abs(std::sin(th)) / R};
  double out = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i) {
    if (d1[i] > 0) out = std::min(out, v[i] / d1[i]);
    if (d2[i] > 0) out = std::min(out, std::sqrt((a[i] - d1[i] * A) / d2[i]));
  }
  return out;
}

TEST(JointSpeedLimit, GantryArcKeepsEveryPointsLimitAndIsCloseToTheTightest) {
  const kinematics::GantryXyz g = gantry();
  const double R = 20.0, A = 1000.0;
  JointSpeedLimit limit(g, Eigen::Quaterniond::Identity(), {A});
  const CircularArc arc({R, 0, 0}, {R, 0, 0}, {0, 0, 0}, Vector3d::UnitZ(), ArcDirection::counter_clockwise);
  ArcLengthTable::Options o;
  o.max_interval_length = 2.0;
  const ArcLengthTable table(arc, o);
  const auto limits = limit.limits(table, nullptr, 1);
  double worst_over = 0.0, worst_slack = 0.0;
  for (std::size_t k = 0; k < limits.size(); ++k) {
    const double s0 = interval_start(limits, k), s1 = limits[k].s_end;
    double tightest = std::numeric_limits<double>::infinity();
    for (int j = 0; j <= 400; ++j) tightest = std::min(tightest, gantry_arc_limit_at((s0 + (s1 - s0) * j / 400) / R, R, A));
    worst_over = std::max(worst_over, limits[k].v_max / tightest - 1);
    worst_slack = std::max(worst_slack, 1 - limits[k].v_max / tightest);
  }
  std::printf("gantry arc R %.0f mm, %zu intervals: limit / pointwise minimum - 1 at most %.2e, slack at most %.2e\n", R,
              limits.size(), worst_over, worst_slack);
  EXPECT_LE(worst_over, 1e-9);   // never faster than some point of the interval allows
  EXPECT_LE(worst_slack, 0.05);  // and not much slower than the tightest point
}

TEST(Kr6JointSpeedLimit, CircleAboutJointOneIsJointOnesSpeedTimesTheRadius) {
  const kinematics::Kinematics& k = *kr6().kinematics;
  JointSpeedLimit limit(k, kDown, {1000.0});
  const double r = 500.0, z = 250.0;
  const CircularArc arc({r, 0, z}, {0, r, z}, {0, 0, z}, Vector3d::UnitZ(), ArcDirection::counter_clockwise);
  const ArcLengthTable table(arc);
  const auto limits = limit.limits(table, nullptr, 3);
  // q1' = 1/r and q6' = -1/r: joint 1 (360 deg/s) is slower than joint 6 (615 deg/s).
  const double expected = k.joints()[0].max_velocity * r;
  for (const SpeedLimitInterval& in : limits) EXPECT_NEAR(in.v_max / expected, 1.0, 1e-6);
  EXPECT_NEAR(std::abs(limit.joints()[0]), pi / 2, 1e-9);  // KUKA's joint 1 turns about -z
}

TEST(JointSpeedLimit, RefusesTravelAndNamesTheJointAndLine) {
  const kinematics::GantryXyz g = gantry();
  JointSpeedLimit limit(g, Eigen::Quaterniond::Identity(), {1000.0});
  const Line line({0, 0, 0}, {0, 0, 350});
  const ArcLengthTable table(line);
  try {
    limit.limits(table, nullptr, 12);
    FAIL() << "no PathError";
  } catch (const PathError& e) {
    EXPECT_EQ(e.line(), 12);
    EXPECT_EQ(e.joint(), 2);
    EXPECT_NE(std::string(e.what()).find("joint 'Z'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("travel"), std::string::npos) << e.what();
  }
}

TEST(JointSpeedLimit, RefusesAPathAccelerationTheJointCannotGive) {
  const kinematics::GantryXyz g = gantry();
  JointSpeedLimit limit(g, Eigen::Quaterniond::Identity(), {2200.0});  // over Z's 2000 mm/s^2
  const Line x({0, 0, 0}, {10, 0, 0});
  const ArcLengthTable along_x(x);
  EXPECT_NO_THROW(limit.limits(along_x, nullptr, 1));
  const Line up({10, 0, 0}, {10, 0, 10});
  const ArcLengthTable table(up);
  EXPECT_THROW_WITH(limit.limits(table, nullptr, 2), PathError, "path acceleration must stay below 2000");
}

TEST(Kr6JointSpeedLimit, RefusesAPathOutOfReach) {
  JointSpeedLimit limit(*kr6().kinematics, kDown, {1000.0});
  const Line line({500, 0, 250}, {1100, 0, 250});
  const ArcLengthTable table(line);
  EXPECT_THROW_WITH(limit.limits(table, nullptr, 4), PathError, "leaves the workspace");
}

}  // namespace
}  // namespace nurbsd::planner
