// The machine's parameter file ([interpreter].parameter_file) as the daemon uses it: one job's
// G10 L2 is kept, and the next job's G54 moves, on a machine loaded afresh (a restart), go there.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "MachineFile.hpp"
#include "ProgramTrajectory.hpp"
#include "interp/ParameterFile.hpp"
#include "RunNurbsPlan.hpp"

namespace nurbsd::test {
namespace {

// The shipped gantry (G54 at machine (300, 300, -75)) keeping its parameters in kept.var beside it.
std::filesystem::path gantry_keeping(const std::filesystem::path& dir) {
  std::ifstream in(NURBSD_GANTRY_TOML);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  return write_file(dir / "gantry.toml", text + "\n[interpreter]\nparameter_file = \"kept.var\"\n");
}

// Runs `program` as a job from the machine's start; the last setpoint's machine position.
Eigen::Vector3d run_job(const machine::MachineFile& m, const std::string& program) {
  std::istringstream in(program);
  machine::ProgramTrajectory job(in, "job.ngc", m, machine::ProgramTrajectory::machine_start(m));
  planner::PathSetpoint sp, last;
  while (job.next(sp)) last = sp;
  // The daemon keeps them once the job's planning has ended.
  m.kept_parameters->replace(*job.source().persistent_parameters());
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
