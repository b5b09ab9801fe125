// The dry run (`load`, `mdi`) on a machine whose tool table file holds a tool [[tools]] has not: the
// interpreter's check must know it as the job does, or `load` refuses what the job would run.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "interp/ProgramPathSource.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "tools/nurbsd/ProgramDryRun.hpp"

namespace nurbsd::daemon {
namespace {

TEST(DryRunKeptTool, AToolOnlyTheToolTableFileHoldsIsKnownAtLoad) {
  const auto dir = std::filesystem::temp_directory_path() / ("nurbsd-dry-tool-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ifstream in(NURBSD_GANTRY_TOML);
    std::ofstream out(dir / "gantry.toml");
    out << in.rdbuf() << "\n[interpreter]\ntool_table_file = \"tool.tbl\"\n";
  }
  // A job's G10 L1 P7 kept tool 7 (40 mm); [[tools]] has 1 and 2 only.
  std::ofstream(dir / "tool.tbl") << "T1 P1 Z50 D6\nT2 P2 Z75 D3\nT7 P7 Z40 D10 ;kept\n";
  const machine::MachineFile m = machine::load_machine_file(dir / "gantry.toml");
  ASSERT_TRUE(m.kept_tools && m.kept_tools->error().empty());
  const DryRun plan = dry_run({"t7.ngc", dir / "t7.ngc", "G43 H7 G0 Z0\nM2\n"}, m, interp::start_position(m.interpreter));
  ASSERT_TRUE(plan.ok()) << plan.error;
  // From the start (G54 Z0 is machine -75, where it stands) up by tool 7's 40 mm: machine Z -35.
  EXPECT_NEAR(plan.length_mm, 40.0, 1e-6);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nurbsd::daemon
