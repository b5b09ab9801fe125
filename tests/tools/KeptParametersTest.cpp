// The machine's parameter file ([interpreter].parameter_file) as the daemon uses it: one job's
// G10 L2 is kept, and the next job's G54 moves, on a machine loaded afresh (a restart), go there.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "MachineFile.hpp"
#include "ProgramTrajectory.hpp"
#include "interp/ParameterFile.hpp"
#include "RunNurbsPlan.hpp"

namespace nurbsd::test {
namespace {

// The shipped gantry (G54 at machine (300, 300, -75); tool 1 50 mm long, 6 mm across; tool 2 75 mm,
// 3 mm) keeping its parameters in kept.var beside it, and what `more` adds to [interpreter].
std::filesystem::path gantry_keeping(const std::filesystem::path& dir, const std::string& more = "") {
  std::ifstream in(NURBSD_GANTRY_TOML);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  return write_file(dir / "gantry.toml", text + "\n[interpreter]\nparameter_file = \"kept.var\"\n" + more);
}

// Runs `program` as a job from the machine's start; the last setpoint's machine position.
Eigen::Vector3d run_job(const machine::MachineFile& m, const std::string& program) {
  std::istringstream in(program);
  machine::ProgramTrajectory job(in, "job.ngc", m, machine::ProgramTrajectory::machine_start(m));
  planner::PathSetpoint sp, last;
  while (job.next(sp)) last = sp;
  // The daemon keeps them once the job's planning has ended.
  m.kept_parameters->replace(*job.source().persistent_parameters());
  // ... and its tool table when it changed a tool.
  const interp::ToolTable tools = *job.source().tool_table();
  if (m.kept_tools && !machine::tool_changes(m.kept_tools->tools(), tools).empty()) m.kept_tools->replace(tools);
  return last.machine;
}

TEST(KeptParameters, AJobsWorkOffsetMovesTheNextJobAfterARestart) {
  const auto dir = temp_dir("kept");
  const auto file = gantry_keeping(dir);
  {
    const machine::MachineFile m = machine::load_machine_file(file);
    ASSERT_TRUE(m.kept_parameters);
    EXPECT_EQ(m.kept_parameters->file(), dir / "kept.var");
    EXPECT_TRUE(m.kept_parameters->values().empty());  // no file yet
    // Before: G54 X0 is the machine file's origin, X 300.
    EXPECT_NEAR(run_job(m, "G54 G0 X0 Y0 Z0\nM2\n").x(), 300.0, 1e-9);
    run_job(m, "G10 L2 P1 X10\nM2\n");
  }
  // A restart: the machine file and its parameter file read again.
  const machine::MachineFile m = machine::load_machine_file(file);
  EXPECT_EQ(m.kept_parameters->values().at(5221), 10.0);    // G54 X, set by G10 L2 P1 X10
  EXPECT_EQ(m.kept_parameters->values().at(5222), 300.0);   // Y and Z as the machine file gave them
  EXPECT_EQ(m.kept_parameters->values().at(5223), -75.0);
  // G54 X300 is machine X 10 + 300; Y 20 is 300 + 20; Z stays at the start, G54 Z0 = -75.
  const Eigen::Vector3d end = run_job(m, "G54 G0 X300 Y20\nM2\n");
  EXPECT_NEAR(end.x(), 310.0, 1e-9);
  EXPECT_NEAR(end.y(), 320.0, 1e-9);
  EXPECT_NEAR(end.z(), -75.0, 1e-9);
  // A program that leaves X out starts where the tool stands, counted in the kept G54: G91 X5 from
  // machine X 300 (the start) ends at 305, not at the old G54's 300 + 5 + (10 - 300).
  EXPECT_NEAR(run_job(m, "G91 G0 X5\nM2\n").x(), 305.0, 1e-9);
  std::filesystem::remove_all(dir);
}

// As LinuxCNC's init starts in the system #5220 names: a job that selected G55 and ended without
// M2 leaves the next one in G55, also after a restart; M2 goes back to G54.
TEST(KeptParameters, TheSelectedSystemHoldsForTheNextJobAfterARestart) {
  const auto dir = temp_dir("kept-g55");
  const auto file = gantry_keeping(dir);
  run_job(machine::load_machine_file(file), "G10 L2 P2 X200 Y250 Z-75\nG55\n");
  const machine::MachineFile m = machine::load_machine_file(file);
  EXPECT_EQ(m.kept_parameters->values().at(5220), 2.0);
  // X0 Y0 of G55 is machine (200, 250), of G54 (300, 300).
  const Eigen::Vector3d in_g55 = run_job(m, "G0 X0 Y0\nM2\n");
  EXPECT_NEAR(in_g55.x(), 200.0, 1e-9);
  EXPECT_NEAR(in_g55.y(), 250.0, 1e-9);
  EXPECT_NEAR(run_job(m, "G0 X0 Y0\nM2\n").x(), 300.0, 1e-9);  // after the M2
  std::filesystem::remove_all(dir);
}

// A G10 L1 of one job is the next job's tool length, also after a restart, from the tool table file.
TEST(KeptToolTable, AJobsToolLengthHoldsForTheNextJobAfterARestart) {
  const auto dir = temp_dir("kept-tools");
  const auto file = gantry_keeping(dir, "tool_table_file = \"tool.tbl\"\n");
  const std::string g43 = "G43 H1 G0 Z0\nM2\n";  // machine Z = G54's -75 + tool 1's length
  {
    const machine::MachineFile m = machine::load_machine_file(file);
    ASSERT_TRUE(m.kept_tools);
    EXPECT_FALSE(m.kept_tools->read_from_file());
    EXPECT_NEAR(run_job(m, g43).z(), -25.0, 1e-9);  // [[tools]]: 50 mm
    EXPECT_FALSE(std::filesystem::exists(dir / "tool.tbl"));  // nothing changed, nothing written
    run_job(m, "G10 L1 P1 Z30\nM2\n");
    EXPECT_EQ(machine::tool_changes(m.interpreter.tools, m.kept_tools->tools()),
              std::vector<std::string>{"tool 1: Z30 D6 (was Z50 D6)"});
    EXPECT_NEAR(run_job(m, g43).z(), -45.0, 1e-9);
  }
  std::ifstream in(dir / "tool.tbl");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), "T1 P1 Z30 D6\nT2 P2 Z75 D3\n");
  const machine::MachineFile m = machine::load_machine_file(file);
  EXPECT_TRUE(m.kept_tools->read_from_file());
  EXPECT_NEAR(run_job(m, g43).z(), -45.0, 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(KeptParameters, ADamagedFileIsAnErrorNamingItsLineAndIsNotOverwritten) {
  const auto dir = temp_dir("kept-bad");
  const auto file = gantry_keeping(dir);
  write_file(dir / "kept.var", "5221 10\n5222 ten\n");
  const machine::MachineFile m = machine::load_machine_file(file);
  EXPECT_NE(m.kept_parameters->error().find("kept.var:2: expected the value of #5222"), std::string::npos)
      << m.kept_parameters->error();
  const std::map<int, double> other{{5221, 1.0}};
  EXPECT_THROW(m.kept_parameters->replace(other), interp::ParameterFileError);
  std::ifstream in(dir / "kept.var");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), "5221 10\n5222 ten\n");
  std::filesystem::remove_all(dir);
}

TEST(KeptParameters, WithoutTheKeyNothingIsKept) {
  EXPECT_FALSE(machine::load_machine_file(NURBSD_GANTRY_TOML).kept_parameters);
}

}  // namespace
}  // namespace nurbsd::test
