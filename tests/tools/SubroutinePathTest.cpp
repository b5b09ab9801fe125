// [interpreter].subroutine_path as the tools read it: the machine file's directories, relative to
// the machine file, and nurbs-plan --check running a program whose subroutines live in them (the
// same InterpreterSettings the daemon's jobs and its dry run at load are given).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <vector>

#include "MachineFile.hpp"
#include "RunNurbsPlan.hpp"

namespace nurbsd::test {
namespace {

namespace fs = std::filesystem;

// The shipped gantry, in `dir` (its URDF-free kinematics need no other file), with `interpreter`
// as its [interpreter] table.
std::string gantry_with(const fs::path& dir, const std::string& interpreter) {
  std::ifstream in(NURBSD_GANTRY_TOML);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  return write_file(dir / "gantry.toml", text + "\n[interpreter]\n" + interpreter + "\n");
}

TEST(SubroutinePath, DirectoriesAreRelativeToTheMachineFileInTheirOrder) {
  const fs::path dir = temp_dir("subpath-load");
  fs::create_directories(dir / "subs");
  fs::create_directories(dir / "cam");
  const machine::MachineFile m =
      machine::load_machine_file(gantry_with(dir, "subroutine_path = [\"subs\", \"" + (dir / "cam").string() + "\"]"));
  EXPECT_EQ(m.interpreter.subroutine_path.directories(), (std::vector<fs::path>{dir / "subs", dir / "cam"}));
  EXPECT_TRUE(machine::load_machine_file(NURBSD_GANTRY_TOML).interpreter.subroutine_path.empty());
  fs::remove_all(dir);
}

TEST(SubroutinePath, AMissingDirectoryOrAWrongTypeIsAnErrorAtItsKey) {
  const fs::path dir = temp_dir("subpath-bad");
  for (const auto& [setting, pattern] : std::vector<std::pair<std::string, std::string>>{
           {"subroutine_path = [\"nowhere\"]",
            R"(gantry\.toml:\d+:\d+: \[interpreter\]\.subroutine_path: '.*/nowhere' is not a directory)"},
           {"subroutine_path = \"subs\"", R"(\[interpreter\]\.subroutine_path: expected an array of directories)"},
           {"subroutine_path = [1]", R"(\[interpreter\]\.subroutine_path: expected an array of directories)"}}) {
    try {
      machine::load_machine_file(gantry_with(dir, setting));
      ADD_FAILURE() << setting << ": loaded";
    } catch (const machine::MachineFileError& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << e.what();
    }
  }
  fs::remove_all(dir);
}

TEST(SubroutinePath, NurbsPlanChecksAProgramWithTheMachinesSubroutineFiles) {
  const fs::path dir = temp_dir("subpath-plan");
  fs::create_directories(dir / "subs");
  write_file(dir / "subs" / "pocket.ngc", "o<pocket> sub\nG1 X#1 Y#1\nG1 X0 Y0\no<pocket> endsub\n");
  write_file(dir / "subs" / "broken.ngc", "o<broken> sub\nG1 X1\nG1 X2 Q5\no<broken> endsub\n");
  const std::string machine = gantry_with(dir, "subroutine_path = [\"subs\"]");
  const std::string ok = write_file(dir / "part.ngc", "G21 G90 G54 F600\nG0 X0 Y0 Z0\no<pocket> call [10]\nM2\n");
  const RunResult r = run_nurbs_plan(ok + " --machine " + machine + " --check");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(": ok: "), std::string::npos) << r.out;
  // Without the machine's path the same program names what it looked for.
  const RunResult without = run_nurbs_plan(ok + " --machine " NURBSD_GANTRY_TOML " --check");
  EXPECT_NE(without.status, 0);
  EXPECT_NE(without.out.find("part.ngc:3:1: error: subroutine O<POCKET> is not defined in this program, and there is "
                             "no subroutine path to look for pocket.ngc in"),
            std::string::npos)
      << without.out;
  // An error in a subroutine file names that file and its line.
  const std::string bad = write_file(dir / "bad.ngc", "G21 G90 G54 F600\nG0 X0 Y0 Z0\no<broken> call\nM2\n");
  const RunResult broken = run_nurbs_plan(bad + " --machine " + machine + " --check");
  EXPECT_NE(broken.status, 0);
  EXPECT_NE(broken.out.find((dir / "subs" / "broken.ngc").string() + ":3:7: error: Q5 is not used"), std::string::npos)
      << broken.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nurbsd::test
