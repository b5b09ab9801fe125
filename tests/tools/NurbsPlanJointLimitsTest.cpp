// nurbs-plan on the KR6 R900 with the joints' limits through the planner, measured from its CSV as
// a scope would: every joint's speed and acceleration by the paper's quadratic fit (eqs. 24-25,
// kinematics::JointMotionEstimator) and by plain finite differences, against the URDF speeds and the machine
// file's accelerations. The same program planned with --no-joint-limits (the Cartesian limits only)
// breaks a joint's limit: that is what the joint limits change. And the paths a robot cannot follow
// are refused before any setpoint, at file:line:col, naming the joint.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "MachineFile.hpp"
#include "RunNurbsPlan.hpp"
#include "kinematics/JointMotionEstimator.hpp"

namespace nurbsd::test {
namespace {

// The shipped KR6 machine file with some lines changed or keys added, written beside the test.
using Edit = std::pair<std::string, std::string>;  // from, to
std::string kr6_variant(const std::string& name, const std::vector<Edit>& edits) {
  std::ifstream in(NURBSD_KR6_TOML);
  std::stringstream text;
  text << in.rdbuf();
  std::string toml = text.str();
  auto replace = [&](const std::string& a, const std::string& b) {
    const std::size_t at = toml.find(a);
    if (at == std::string::npos) throw std::runtime_error("kr6r900.toml lacks " + a);
    toml.replace(at, a.size(), b);
  };
  const std::string urdf = std::filesystem::path(NURBSD_KR6_TOML).parent_path() / "kr6r900.urdf";
  replace("urdf = \"kr6r900.urdf\"", "urdf = \"" + urdf + "\"");
  for (const auto& [from, to] : edits) replace(from, to);
  return write_file(temp_dir("joints") / (name + ".toml"), toml);
}

const Edit kTangentMode{"solver = \"opw\"", "solver = \"opw\"\norientation_mode = \"x_tangent_pose\""};
Edit orientation_speed(const std::string& deg_s) {
  return {"max_jerk_mm_s3 = 20000", "max_jerk_mm_s3 = 20000\nmax_orientation_deg_s = " + deg_s};
}

struct JointTrace {
  std::vector<double> t;
  std::vector<kinematics::JointVector> q;  // rad
  std::vector<Eigen::Quaterniond> tool;
};

JointTrace read_joints(const std::string& csv, int joints) {
  std::ifstream in(csv);
  std::string row;
  std::getline(in, row);
  std::map<std::string, int> column;
  {
    std::istringstream h(row);
    std::string name;
    for (int i = 0; std::getline(h, name, ','); ++i) column[name] = i;
  }
  JointTrace tr;
  while (std::getline(in, row)) {
    std::vector<double> v;
    std::istringstream s(row);
    std::string cell;
    while (std::getline(s, cell, ',')) v.push_back(std::stod(cell));
    kinematics::JointVector q(joints);
    for (int j = 0; j < joints; ++j) q[j] = v[std::size_t(column.at("j" + std::to_string(j + 1)))] * M_PI / 180.0;
    tr.t.push_back(v[0]);
    tr.q.push_back(q);
    tr.tool.emplace_back(v[std::size_t(column.at("qw"))], v[std::size_t(column.at("qx"))], v[std::size_t(column.at("qy"))],
                         v[std::size_t(column.at("qz"))]);
  }
  return tr;
}

struct JointPeaks {
  std::vector<double> fit_speed, fit_accel, fd_speed, fd_accel, step;  // per joint: |.| / limit
  double worst(const std::vector<double>& v) const { return *std::max_element(v.begin(), v.end()); }
};

// Largest |speed| / limit and |acceleration| / limit per joint, by both estimators, and the largest
// per-cycle step / (speed limit * cycle).
JointPeaks measure(const JointTrace& tr, std::span<const kinematics::JointLimit> limits) {
  const int n = static_cast<int>(limits.size());
  JointPeaks p;
  for (auto* v : {&p.fit_speed, &p.fit_accel, &p.fd_speed, &p.fd_accel, &p.step}) v->assign(std::size_t(n), 0.0);
  kinematics::JointMotionEstimator est(n);
  kinematics::JointMotion fit{kinematics::JointVector(n), kinematics::JointVector(n)}, fd = fit;
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    est.push(tr.t[k], tr.q[k]);
    if (k > 0)
      for (int j = 0; j < n; ++j)
        p.step[std::size_t(j)] = std::max(p.step[std::size_t(j)], std::abs(tr.q[k][j] - tr.q[k - 1][j]) /
                                                                       (limits[std::size_t(j)].max_velocity * (tr.t[k] - tr.t[k - 1])));
    if (!est.ready()) continue;
    est.quadratic_fit(fit);
    est.finite_difference(fd);
    for (int j = 0; j < n; ++j) {
      const auto J = std::size_t(j);
      p.fit_speed[J] = std::max(p.fit_speed[J], std::abs(fit.velocity[j]) / limits[J].max_velocity);
      p.fit_accel[J] = std::max(p.fit_accel[J], std::abs(fit.acceleration[j]) / limits[J].max_accel);
      p.fd_speed[J] = std::max(p.fd_speed[J], std::abs(fd.velocity[j]) / limits[J].max_velocity);
      p.fd_accel[J] = std::max(p.fd_accel[J], std::abs(fd.acceleration[j]) / limits[J].max_accel);
    }
  }
  return p;
}

void print(const char* what, const JointPeaks& p, std::span<const kinematics::JointLimit> limits) {
  std::printf("[ %s ] per joint, share of its limit (quadratic fit / finite differences):\n", what);
  for (std::size_t j = 0; j < limits.size(); ++j)
    std::printf("  %s: speed %.4f / %.4f, accel %.4f / %.4f, cycle step %.4f\n", limits[j].name.c_str(), p.fit_speed[j],
                p.fd_speed[j], p.fit_accel[j], p.fd_accel[j], p.step[j]);
}

// A C2 cubic G06.2 hook (P4: order 4) within 150 mm of G54: the tool X follows its tangent (x_tangent_pose), so
// joint 6 turns with the curvature, and at F15000 (the machine's 250 mm/s) the curvature changes too
// fast for joint 6's 2500 deg/s^2 unless the planner slows down there. It starts along -X, where the
// tool X points with the machine's fixed tool orientation, so the first setpoint needs no turn.
constexpr const char* kHook =
    "(cubic hook: tool X along the tangent)\n"
    "G21 G90 G17 G64 G54\n"
    "G1 F15000\n"
    "G06.2 P4 K0 X0 Y0 Z0\n"
    "K0 X-26.5 Y0\n"
    "K0 X-53 Y0\n"
    "K0 X-79.5 Y39.75\n"
    "K0.25 X-39.75 Y79.5\n"
    "K0.5 X0 Y79.5\n"
    "K0.75 X39.75 Y79.5\n"
    "K1\nK1\nK1\nK1\n"
    "M2\n";

TEST(NurbsPlanJointLimits, Kr6SetpointsKeepEveryJointInsideItsLimits) {
  // At 1000 mm/s^2 of path acceleration (the shipped KR6 has 450) the hook drives joint 6 past its limit.
  const std::string machine_file =
      kr6_variant("kr6-tangent", {kTangentMode, {"max_accel_mm_s2 = 450", "max_accel_mm_s2 = 1000"}});
  const machine::MachineFile machine = machine::load_machine_file(machine_file);
  const auto limits = machine.kinematics.kinematics->joints();
  const auto dir = temp_dir("joints");
  const std::string ngc = write_file(dir / "hook.ngc", kHook);

  const std::string limited = (dir / "hook.csv").string(), cartesian = (dir / "hook-cartesian.csv").string();
  const RunResult with = run_nurbs_plan(ngc + " --machine " + machine_file + " --csv " + limited);
  ASSERT_EQ(with.status, 0) << with.out;
  const RunResult without = run_nurbs_plan(ngc + " --machine " + machine_file + " --no-joint-limits --csv " + cartesian);
  ASSERT_EQ(without.status, 0) << without.out;

  const JointTrace tr = read_joints(limited, 6), tr0 = read_joints(cartesian, 6);
  const JointPeaks p = measure(tr, limits), p0 = measure(tr0, limits);
  print("joint limits", p, limits);
  print("Cartesian limits only", p0, limits);
  std::printf("  duration %.3f s with the joint limits, %.3f s without\n", tr.t.back(), tr0.t.back());

  // Without them joint 6 is driven over its acceleration limit (by more than estimator noise)...
  EXPECT_GT(p0.fit_accel[5], 1.02);
  EXPECT_GT(p0.fd_accel[5], 1.02);
  // ...with them every joint stays inside (floating-point noise only: the CSV's 1e-9 deg digits),
  // and the joints are continuous: no cycle steps further than the joint's speed allows.
  for (std::size_t j = 0; j < limits.size(); ++j) {
    EXPECT_LE(p.fit_speed[j], 1.0 + 1e-6) << limits[j].name;
    EXPECT_LE(p.fd_speed[j], 1.0 + 1e-6) << limits[j].name;
    EXPECT_LE(p.fit_accel[j], 1.0 + 1e-6) << limits[j].name;
    EXPECT_LE(p.fd_accel[j], 1.0 + 1e-6) << limits[j].name;
    EXPECT_LE(p.step[j], 1.0 + 1e-6) << limits[j].name;
  }
  // Joint 6 is the binding one: the slow-down is not wasted on a joint with room to spare.
  EXPECT_GT(p.fit_accel[5], 0.6);
  EXPECT_GT(tr.t.back(), tr0.t.back());
}

struct Refusal {
  const char* name;
  const char* program;
  const char* where;  // file:line:col suffix expected
  const char* joint;  // the joint named, or empty
  const char* what;
};

void expect_refused(const std::string& machine_file, const Refusal& r) {
  const auto dir = temp_dir("joints");
  const std::string ngc = write_file(dir / (std::string(r.name) + ".ngc"), r.program);
  const std::string csv = (dir / (std::string(r.name) + ".csv")).string();
  std::filesystem::remove(csv);
  const RunResult out = run_nurbs_plan(ngc + " --machine " + machine_file + " --csv " + csv);
  std::printf("[ %s ] %s", r.name, out.out.c_str());
  EXPECT_EQ(out.status, 1) << out.out;
  EXPECT_NE(out.out.find(ngc + r.where + " error: "), std::string::npos) << out.out;
  if (*r.joint) EXPECT_NE(out.out.find(std::string("joint '") + r.joint + "'"), std::string::npos) << out.out;
  EXPECT_NE(out.out.find(r.what), std::string::npos) << out.out;
  EXPECT_FALSE(std::filesystem::exists(csv));  // nothing half-done
}

TEST(NurbsPlanJointLimits, Kr6RefusesTravelAndWorkspaceBeforeMotion) {
  // A half circle about joint 1's axis (the robot's foot is at G54 X-500) towards its back.
  expect_refused(NURBSD_KR6_TOML, {"behind", "G21 G90 G54\nG0 X0 Y0 Z0\nG1 F6000\nG3 X-1000 Y0 I-500 J0\nM2\n", ":4:1:",
                                   "joint_a1", "outside its travel [-170, 170] deg"});
  expect_refused(NURBSD_KR6_TOML,
                 {"far", "G21 G90 G54\nG0 X0 Y0 Z0\n\nG1 F6000 X600\nM2\n", ":4:1:", "", "leaves the workspace"});
}

TEST(NurbsPlanJointLimits, Kr6RefusesThePathThroughTheWristSingularity) {
  // With the tool tilted 30 degrees off down, the wrist is straight (J5 = 0) at about G54 X109.409
  // Z72.939 on Y0; the move along X a micrometre beside it would swing joint 4 half a turn at once.
  // (With the tool straight down, the wrist passes J5 = 0 with joint 4 standing still: no refusal.)
  const std::string tilted = kr6_variant(
      "kr6-tilted", {{"tool_orientation_rpy_deg = [0.0, 180.0, 0.0]", "tool_orientation_rpy_deg = [0.0, 150.0, 0.0]"}});
  // G61: the corners are stops, so what is refused is the move past J5 = 0, not a micrometre blend beside it.
  expect_refused(tilted, {"wrist", "G21 G90 G61 G54\nG0 X60 Y0 Z72.939\nG1 F3000 Y0.001\nG1 X150\nM2\n", ":4:1:", "joint_a4",
                          "singularity"});
}

TEST(NurbsPlanJointLimits, TangentToolTurnsOnTheSpotAtAnExactStopCornerAndRefusesVerticalMoves) {
  const std::string tangent = kr6_variant("kr6-tangent-refusals", {kTangentMode});
  // The first move starts along -X, where the fixed tool X points; at the G61 corner the tool turns 90 deg on
  // the spot, at rest (issue #14; it was refused). (A G64 P blend there would have to turn the tool as fast:
  // refused, as a joint rate.)
  const auto dir = temp_dir("joints");
  const std::string ngc = write_file(dir / "corner.ngc", "G21 G90 G61 G54\nG1 F6000 X-50\nG1 Y50\nM2\n");
  const std::string csv = (dir / "corner.csv").string();
  const RunResult out = run_nurbs_plan(ngc + " --machine " + tangent + " --csv " + csv);
  ASSERT_EQ(out.status, 0) << out.out;
  const JointTrace tr = read_joints(csv, 6);
  EXPECT_NEAR(tr.tool.front().angularDistance(tr.tool.back()), M_PI / 2, 1e-6);
  const machine::MachineFile machine = machine::load_machine_file(tangent);  // joints() is a view into it
  const auto limits = machine.kinematics.kinematics->joints();
  const JointPeaks peaks = measure(tr, limits);
  for (std::size_t j = 0; j < limits.size(); ++j) {
    EXPECT_LE(peaks.fd_speed[j], 1.0 + 1e-6) << limits[j].name;
    EXPECT_LE(peaks.fd_accel[j], 1.0 + 1e-6) << limits[j].name;
  }
  // Along the surface normal the tool X has no tangent to follow.
  expect_refused(tangent, {"vertical", "G21 G90 G54\nG1 F6000 X-50\nG1 Z50\nM2\n", ":3:1:", "",
                           "the path tangent is parallel to the surface normal"});
}

TEST(NurbsPlanJointLimits, MachineFileOrientationKeys) {
  const machine::MachineFile fixed = machine::load_machine_file(NURBSD_KR6_TOML);
  EXPECT_EQ(fixed.orientation_mode, planner::OrientationMode::fixed_orient);
  EXPECT_TRUE(std::isinf(fixed.limits.max_orientation_rad_s));
  const machine::MachineFile tangent =
      machine::load_machine_file(kr6_variant("kr6-keys", {kTangentMode, orientation_speed("90")}));
  EXPECT_EQ(tangent.orientation_mode, planner::OrientationMode::x_tangent_pose);
  EXPECT_NEAR(tangent.limits.max_orientation_rad_s, M_PI / 2, 1e-15);
  auto expect_error = [](const std::string& file, const std::string& text) {
    try {
      machine::load_machine_file(file);
      ADD_FAILURE() << "no error, expected " << text;
    } catch (const machine::MachineFileError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  expect_error(kr6_variant("kr6-bad-mode", {{"solver = \"opw\"", "solver = \"opw\"\norientation_mode = \"z_pose\""}}),
               "[kinematics].orientation_mode: expected \"fixed_orient\" or \"x_tangent_pose\", got \"z_pose\"");
  expect_error(kr6_variant("kr6-bad-speed", {orientation_speed("0")}),
               "[path].max_orientation_deg_s");
}

TEST(NurbsPlanJointLimits, OrientationSpeedStaysInsideTheMachinesLimit) {
  // The hook turns the tool with its tangent; [path] max_orientation_deg_s = 60 bounds how fast.
  const double w_max = 60.0;
  const std::string machine_file = kr6_variant("kr6-tangent-slow", {kTangentMode, orientation_speed("60")});
  const auto dir = temp_dir("joints");
  const std::string ngc = write_file(dir / "hook-slow.ngc", kHook), csv = (dir / "hook-slow.csv").string();
  const RunResult r = run_nurbs_plan(ngc + " --machine " + machine_file + " --csv " + csv);
  ASSERT_EQ(r.status, 0) << r.out;
  const JointTrace tr = read_joints(csv, 6);
  double worst = 0.0;
  for (std::size_t k = 1; k < tr.t.size(); ++k)
    worst = std::max(worst, tr.tool[k].angularDistance(tr.tool[k - 1]) / (tr.t[k] - tr.t[k - 1]) * 180 / M_PI);
  std::printf("[ orientation ] largest tool turn between setpoints: %.4f deg/s (limit %.0f)\n", worst, w_max);
  EXPECT_LE(worst, w_max * (1 + 1e-6));
  EXPECT_GT(worst, 0.9 * w_max);  // the limit binds: the hook turns faster than that at full feed
}

}  // namespace
}  // namespace nurbsd::test
