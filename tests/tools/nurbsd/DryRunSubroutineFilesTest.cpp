// The daemon's LOAD validation (dry_run) calls a program's subroutine files from the machine's
// [interpreter].subroutine_path, as its jobs and nurbs-plan do: the file's moves are planned, and an
// error in it names that file and its line.
#include "tools/nurbsd/ProgramDryRun.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "TempDirectory.hpp"
#include "interp/ProgramPathSource.hpp"

namespace {

using nurbsd::daemon::DryRun;
using nurbsd::daemon::test::TempDirectory;

TEST(DryRunSubroutineFiles, TheMachinesSubroutineFilesRunAndTheirErrorsNameThem) {
  const TempDirectory dir;
  dir.write("subs/pocket.ngc", "o<pocket> sub\nG1 X#1 Y#1\nG1 X0 Y[#1 * 2]\nG1 X0 Y0\no<pocket> endsub\n");
  const auto broken = dir.write("subs/broken.ngc", "o<broken> sub\nG1 X1\nG1 X2 Q5\no<broken> endsub\n");
  std::ifstream in(NURBSD_GANTRY_TOML);
  const std::string gantry((std::istreambuf_iterator<char>(in)), {});
  const auto toml = dir.write("gantry.toml", gantry + "\n[interpreter]\nsubroutine_path = [\"subs\"]\n");
  const nurbsd::machine::MachineFile machine = nurbsd::machine::load_machine_file(toml);
  const auto start = nurbsd::interp::start_position(machine.interpreter);
  const DryRun ok = nurbsd::daemon::dry_run(
      {"part.ngc", {}, "G21 G90 G54 F600\nG0 X0 Y0 Z0\no<pocket> call [10]\nM2\n"}, machine, start);
  EXPECT_TRUE(ok.ok()) << ok.error;
  // The same as the program with the subroutine written into it: the file's three feeds planned.
  const DryRun inline_sub = nurbsd::daemon::dry_run(
      {"inline.ngc", {}, "G21 G90 G54 F600\nG0 X0 Y0 Z0\nG1 X10 Y10\nG1 X0 Y20\nG1 X0 Y0\nM2\n"}, machine, start);
  ASSERT_TRUE(inline_sub.ok()) << inline_sub.error;
  EXPECT_EQ(ok.moves, inline_sub.moves);
  EXPECT_GE(ok.moves, 3u);
  EXPECT_NEAR(ok.length_mm, inline_sub.length_mm, 1e-9);
  EXPECT_NEAR(ok.duration_s, inline_sub.duration_s, 1e-9);
  const DryRun bad = nurbsd::daemon::dry_run({"bad.ngc", {}, "G21 G90 G54 F600\nG0 X0 Y0 Z0\no<broken> call\nM2\n"},
                                             machine, start);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error.rfind(broken.string() + ":3:7: ", 0), 0u) << bad.error;
}

}  // namespace
