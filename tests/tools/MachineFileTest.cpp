// The machine-file loader: the shipped machines load with the values they state, and a wrong key
// is an error naming the file, the line and the key.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "MachineFile.hpp"
#include "RunNurbsPlan.hpp"

namespace nurbsd::test {
namespace {

TEST(MachineFile, GantryHandsOutEverySection) {
  const machine::MachineFile m = machine::load_machine_file(NURBSD_GANTRY_TOML);
  EXPECT_EQ(m.name, "gantry-xyz");
  EXPECT_DOUBLE_EQ(m.cycle_hz, 1000.0);
  EXPECT_DOUBLE_EQ(m.limits.cycle_s, 1e-3);
  EXPECT_DOUBLE_EQ(m.limits.tolerance_mm, 0.005);
  EXPECT_DOUBLE_EQ(m.limits.max_feed_mm_s, 250.0);
  // Y has two motors at 300 mm/s; Z is the slow axis.
  EXPECT_DOUBLE_EQ(m.limits.axes[1].max_velocity, 300.0);
  EXPECT_DOUBLE_EQ(m.limits.axes[2].max_velocity, 150.0);
  EXPECT_DOUBLE_EQ(m.limits.axes[2].max_accel, 2000.0);
  EXPECT_DOUBLE_EQ(m.limits.axes[0].max_jerk, 100000.0);
  EXPECT_DOUBLE_EQ(m.limits.axes[2].max_jerk, 80000.0);
  EXPECT_EQ(m.interpreter.work_offsets.at(54), Eigen::Vector3d(300, 300, -75));
  ASSERT_TRUE(m.interpreter.tools.find(1));
  EXPECT_DOUBLE_EQ(m.interpreter.tools.find(1)->length_mm(), 50.0);
  EXPECT_DOUBLE_EQ(m.interpreter.tools.find(2)->diameter_mm, 3.0);
  EXPECT_FALSE(m.interpreter.tools.find(3));
  EXPECT_EQ(m.interpreter.g28_home_mm, Eigen::Vector3d(300, 300, 0));
  // The G54 box X, Y -250..250 and Z -50..50 lies inside every motor's travel.
  for (double x : {-250.0, 250.0})
    for (double z : {-50.0, 50.0}) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = Eigen::Vector3d(x, x, z) + m.interpreter.work_offsets.at(54);
      kinematics::JointVector q(m.kinematics.kinematics->joint_count());
      EXPECT_TRUE(m.kinematics.kinematics->inverse(pose, q, q)) << x << " " << z;
      EXPECT_EQ(m.kinematics.kinematics->first_joint_outside_travel(q), -1) << x << " " << z;
    }
}

TEST(MachineFile, RobotHasNoCartesianAxisLimits) {
  const machine::MachineFile m = machine::load_machine_file(NURBSD_KR6_TOML);
  EXPECT_EQ(m.kinematics.kinematics->cartesian_dof(), 6);
  EXPECT_TRUE(std::isinf(m.limits.axes[0].max_velocity));
}

std::string variant(const std::string& from, const std::string& to) {
  std::ifstream in(NURBSD_GANTRY_TOML);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  // Next to the original, so the kinematics' relative paths still resolve.
  return write_file(temp_dir("machine") / "variant.toml", text);
}

void expect_error(const std::string& file, const std::string& pattern) {
  try {
    machine::load_machine_file(file);
    ADD_FAILURE() << "no error, expected " << pattern;
  } catch (const machine::MachineFileError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << e.what();
  }
}

TEST(MachineFile, SoftLimitsAreInsideTheTravelPerJoint) {
  const machine::MachineFile m = machine::load_machine_file(NURBSD_GANTRY_TOML);
  ASSERT_EQ(m.soft_limits.joints().size(), 4u);
  EXPECT_DOUBLE_EQ(m.soft_limits.joints()[0].min, 10.0);
  EXPECT_DOUBLE_EQ(m.soft_limits.joints()[0].max, 590.0);
  EXPECT_DOUBLE_EQ(m.soft_limits.joints()[3].max, 145.0);
  // A KR6 joint's soft limits are degrees in the file, radians inside; a joint without them keeps its travel.
  const machine::MachineFile kr6 = machine::load_machine_file(NURBSD_KR6_CAN_TOML);
  EXPECT_NEAR(kr6.soft_limits.joints()[0].max, 160.0 * M_PI / 180.0, 1e-12);
  EXPECT_FALSE(kr6.soft_limits.joints()[1].from_file);
  EXPECT_DOUBLE_EQ(kr6.soft_limits.joints()[1].max, kr6.kinematics.kinematics->joints()[1].max);
  expect_error(variant("soft_max = 590.0", "soft_max = 600.5"),
               R"(variant\.toml:\d+:\d+: \[\[joints\]\]\[0\]\.soft_max: expected a soft limit inside the travel 0\.\.600 mm)");
  expect_error(variant("soft_min = 10.0", "soft_min = 595.0"),
               R"(\[\[joints\]\]\[0\]\.soft_max: expected soft_min below soft_max)");
  expect_error(variant("soft_min = 10.0", "soft_min = \"low\""), R"(\[\[joints\]\]\[0\]\.soft_min: expected a number \(mm\))");
}

TEST(MachineFile, G64WithoutPBlendsOnlyWhereTheMachineSaysWithinWhat) {
  EXPECT_DOUBLE_EQ(machine::load_machine_file(NURBSD_GANTRY_TOML).interpreter.blend_tolerance_mm, 0.0);
  EXPECT_DOUBLE_EQ(machine::load_machine_file(NURBSD_KR6_TOML).interpreter.blend_tolerance_mm, 0.0);
  const auto m = machine::load_machine_file(variant("tolerance_mm = 0.005", "tolerance_mm = 0.005\nblend_tolerance_mm = 0.02"));
  EXPECT_DOUBLE_EQ(m.interpreter.blend_tolerance_mm, 0.02);
  EXPECT_DOUBLE_EQ(m.limits.tolerance_mm, 0.005);
  EXPECT_DOUBLE_EQ(
      machine::load_machine_file(variant("tolerance_mm = 0.005", "tolerance_mm = 0.005\nblend_tolerance_mm = 0"))
          .interpreter.blend_tolerance_mm,
      0.0);
  expect_error(variant("tolerance_mm = 0.005", "tolerance_mm = 0.005\nblend_tolerance_mm = -0.1"),
               R"(variant\.toml:\d+:\d+: \[path\]\.blend_tolerance_mm: expected .* >= 0)");
}

TEST(MachineFile, ErrorsNameFileLineAndKey) {
  expect_error(variant("tolerance_mm = 0.005", "tolerance_mm = -1"),
               R"(variant\.toml:\d+:\d+: \[path\]\.tolerance_mm: expected .* greater than 0)");
  expect_error(variant("max_jerk_mm_s3 = 50000", "max_jerk = 50000"),
               R"(variant\.toml:\d+:\d+: \[path\]\.max_jerk_mm_s3: missing)");
  expect_error(variant("hz = 1000", "hz = \"fast\""), R"(variant\.toml:\d+:\d+: \[cycle\]\.hz: expected)");
  expect_error(variant("G54 = [300.0, 300.0, -75.0]", "G53 = [0.0, 0.0, 0.0]"),
               R"(\[work_offsets\]\.G53: expected a work offset named G54 to G59)");
  expect_error(variant("max_accel_mm_s2 = 1500", "max_accel_mm_s2 = 2500"),
               R"(\[path\]: path acceleration 2500 mm/s\^2 must be below axis Z's 2000)");
  expect_error(variant("max_jerk = 80000.0", "max_jerk = 40000.0"),
               R"(\[path\]: path jerk 50000 mm/s\^3 must be below axis Z's 40000)");
  expect_error(variant("max_jerk = 80000.0", "max_jerk = -1.0"),
               R"(variant\.toml:\d+:\d+: \[\[joints\]\]\[3\]\.max_jerk: expected the jerk limit \(mm/s\^3\) greater than 0)");
}

TEST(MachineFile, AxisJerkIsOptional) {
  // Without max_jerk on Y's motors only the path jerk bounds Y; X and Z keep theirs.
  std::ifstream in(NURBSD_GANTRY_TOML);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  for (int k = 0; k < 3; ++k) text.replace(text.find("max_jerk = 100000.0"), 19, k == 0 ? "max_jerk = 90000.0" : "");
  const machine::MachineFile m = machine::load_machine_file(write_file(temp_dir("machine") / "no-y-jerk.toml", text));
  EXPECT_DOUBLE_EQ(m.limits.axes[0].max_jerk, 90000.0);
  EXPECT_TRUE(std::isinf(m.limits.axes[1].max_jerk));
  EXPECT_DOUBLE_EQ(m.limits.axes[2].max_jerk, 80000.0);
}

TEST(NurbsPlanCli, BadProgramIsRefusedWithFileLineColumnAndNoCsv) {
  const auto dir = temp_dir("cli");
  const std::string ngc = write_file(dir / "bad.ngc", "G21 G90\nG1 X10 F600\nG1 X20 Q5\n");
  const std::string csv = (dir / "bad.csv").string();
  const RunResult r = run_nurbs_plan(ngc + " --machine " NURBSD_GANTRY_TOML " --csv " + csv);
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(bad\.ngc:3:\d+: error: )"))) << r.out;
  EXPECT_FALSE(std::filesystem::exists(csv));
  EXPECT_FALSE(std::filesystem::exists(csv + ".part"));
}

TEST(NurbsPlanCli, CheckAndJsonSummary) {
  const std::string sample = std::string(NURBSD_SAMPLES_DIR) + "/sample-mix.ngc";
  const RunResult check = run_nurbs_plan(sample + " --machine " NURBSD_GANTRY_TOML " --check");
  EXPECT_EQ(check.status, 0) << check.out;
  EXPECT_NE(check.out.find(": ok: "), std::string::npos) << check.out;
  const RunResult json = run_nurbs_plan(sample + " --machine " NURBSD_GANTRY_TOML " --json");
  EXPECT_EQ(json.status, 0) << json.out;
  for (const char* key : {"\"blocks\"", "\"path_length_mm\"", "\"duration_s\"", "\"peak_feed_mm_s\"", "\"max_chord_error_mm\""})
    EXPECT_NE(json.out.find(key), std::string::npos) << key << " in " << json.out;
}

TEST(NurbsPlanCli, RobotCsvHasOrientationAndJoints) {
  const auto dir = temp_dir("robot");
  const std::string ngc = write_file(dir / "square.ngc", "G21 G90 G17\nG1 X50 F3000\nY50\nX0\nY0\nM2\n");
  const std::string csv = (dir / "robot.csv").string();
  const RunResult r = run_nurbs_plan(ngc + " --machine " NURBSD_KR6_TOML " --csv " + csv);
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(csv);
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header, "t,x,y,z,feed,line,mx,my,mz,qw,qx,qy,qz,j1,j2,j3,j4,j5,j6");
}

}  // namespace
}  // namespace nurbsd::test
