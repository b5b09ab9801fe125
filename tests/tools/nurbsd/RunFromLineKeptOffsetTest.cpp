// Run from a line on a machine whose parameter file keeps another G54 than its machine file: the
// approach is written in G54 words, so it must count them in the kept origin, or it ends where the
// machine file's G54 would put the line, not where the program from the line starts.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "interp/ParameterFile.hpp"
#include "interp/ProgramPathSource.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "tools/machine-file/ProgramTrajectory.hpp"
#include "tools/nurbsd/RunFromLine.hpp"

namespace nurbsd::daemon {
namespace {

TEST(RunFromLineKeptOffset, TheApproachEndsAtTheLinesStartInTheKeptG54) {
  const auto dir = std::filesystem::temp_directory_path() / ("nurbsd-rfl-kept-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ifstream in(NURBSD_GANTRY_TOML);
    std::ofstream out(dir / "gantry.toml");
    out << in.rdbuf() << "\n[interpreter]\nparameter_file = \"kept.var\"\n";
  }
  // The machine file's G54 is machine (300, 300, -75); a G10 L2 P1 X310 Y290 kept it elsewhere.
  interp::write_parameter_file(dir / "kept.var", {{5221, 310.0}, {5222, 290.0}, {5223, -75.0}});
  const machine::MachineFile m = machine::load_machine_file(dir / "gantry.toml");
  ASSERT_TRUE(m.kept_parameters && m.kept_parameters->error().empty());

  const ProgramText program{"p.ngc", dir / "p.ngc", "G54 G0 X10 Y20 Z5\nG1 X30 F600\nG1 Y40\nM2\n"};
  const Eigen::Vector3d start = interp::start_position(m.interpreter);
  const RunFromLine r = run_from_line(program, 3, m, start);
  ASSERT_TRUE(r.ok()) << r.error;
  // Line 3 starts where line 2 ends: G54 (30, 20, 5), machine (310 + 30, 290 + 20, -75 + 5).
  EXPECT_NEAR(r.point.x(), 340.0, 1e-9);
  EXPECT_NEAR(r.point.y(), 310.0, 1e-9);
  EXPECT_NEAR(r.point.z(), -70.0, 1e-9);

  // The approach, run as the daemon runs it from where the tool stands, ends there.
  std::istringstream in(r.approach.text);
  machine::ProgramTrajectory approach(in, r.approach.name, m, {start, {}});
  planner::PathSetpoint sp, last;
  while (approach.next(sp)) last = sp;
  EXPECT_NEAR((last.machine - r.point).norm(), 0.0, 1e-6) << r.approach.text;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nurbsd::daemon
