// The daemon's LOAD validation (dry_run) on the KR6 R900: the joints' limits go through the planner
// there too, so a program crossing a joint's travel or passing the wrist singularity is refused at
// file:line:col naming the joint, before anything moves; a program inside them is accepted.
#include "tools/nurbsd/ProgramDryRun.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "interp/ProgramPathSource.hpp"

namespace {

using nurbsd::daemon::ProgramText;

nurbsd::daemon::DryRun load(const nurbsd::machine::MachineFile& machine, const std::string& name, const std::string& text) {
  return nurbsd::daemon::dry_run({name, {}, text}, machine, nurbsd::interp::start_position(machine.interpreter));
}

const nurbsd::machine::MachineFile& kr6() {
  static const nurbsd::machine::MachineFile m = nurbsd::machine::load_machine_file(NURBSD_KR6_TOML);
  return m;
}

TEST(DryRunJointLimits, Kr6AcceptsACircleAroundG54) {
  const nurbsd::daemon::DryRun r = load(kr6(), "circle.ngc", "G21 G90 G17 G54\nG0 X100 Y0 Z0\nG1 F15000\nG3 X100 Y0 I-100 J0\nM2\n");
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_GT(r.cycles, 0u);
}

TEST(DryRunJointLimits, Kr6RefusesTheTravelOfJointOne) {
  const nurbsd::daemon::DryRun r = load(kr6(), "behind.ngc", "G21 G90 G54\nG0 X0 Y0 Z0\nG1 F6000\nG3 X-1000 Y0 I-500 J0\nM2\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error.rfind("behind.ngc:4:1: ", 0), 0u) << r.error;
  EXPECT_NE(r.error.find("joint 'joint_a1'"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("travel"), std::string::npos) << r.error;
}

TEST(DryRunJointLimits, Kr6RefusesTheWristSingularity) {
  // The shipped machine with the tool tilted 30 degrees off down (see NurbsPlanJointLimitsTest).
  std::ifstream in(NURBSD_KR6_TOML);
  std::stringstream text;
  text << in.rdbuf();
  std::string toml = text.str();
  const std::string down = "tool_orientation_rpy_deg = [0.0, 180.0, 0.0]";
  ASSERT_NE(toml.find(down), std::string::npos);
  toml.replace(toml.find(down), down.size(), "tool_orientation_rpy_deg = [0.0, 150.0, 0.0]");
  const std::filesystem::path dir = std::filesystem::path(NURBSD_KR6_TOML).parent_path();
  toml.replace(toml.find("urdf = \"kr6r900.urdf\""), 21, "urdf = \"" + (dir / "kr6r900.urdf").string() + "\"");
  const auto file = std::filesystem::temp_directory_path() / ("nurbsd-dry-run-tilted-" + std::to_string(getpid()) + ".toml");
  std::ofstream(file) << toml;
  const nurbsd::machine::MachineFile tilted = nurbsd::machine::load_machine_file(file);
  std::filesystem::remove(file);
  const nurbsd::daemon::DryRun r = load(tilted, "wrist.ngc", "G21 G90 G61 G54\nG0 X60 Y0 Z72.939\nG1 F3000 Y0.001\nG1 X150\nM2\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error.rfind("wrist.ngc:4:1: ", 0), 0u) << r.error;
  EXPECT_NE(r.error.find("joint 'joint_a4'"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("singularity"), std::string::npos) << r.error;
}

}  // namespace
