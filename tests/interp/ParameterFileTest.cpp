// The parameter file: what one job leaves (G10 L2, G28.1) the next job reads, and a file being
// replaced is never seen half-written.

#include "interp/ParameterFile.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "interp/GcodeInterpreter.hpp"

namespace nurbsd::interp {
namespace {

namespace fs = std::filesystem;

class ParameterFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("nurbsd-params-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ParameterFileTest, OffsetsCarryFromOneJobToTheNext) {
  const fs::path file = dir_ / "nurbsd.var";
  EXPECT_TRUE(read_parameter_file(file).empty());  // the first job: no file yet
  {
    std::istringstream in("G10 L2 P1 X12.5 Y-3\nG0 X1 Y1 Z1\nG28.1\nM2\n");
    GcodeInterpreter job(in, "first.ngc");
    while (job.next_block()) {
    }
    write_parameter_file(file, job.persistent_parameters());
  }
  InterpreterSettings next;
  next.parameters = read_parameter_file(file);
  std::istringstream in("G0 X0 Y0\nG28\nM2\n");
  GcodeInterpreter job(in, "second.ngc", next);
  std::vector<Eigen::Vector3d> ends;
  while (auto b = job.next_block())
    if (const auto* r = std::get_if<RapidMove>(&b->payload)) ends.push_back(r->end + b->modal.work_offset_mm);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(ends[0], Eigen::Vector3d(12.5, -3, 0));  // G54 as the first job set it
  EXPECT_EQ(ends[1], Eigen::Vector3d(13.5, -2, 1));  // G28 where the first job stored it
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

// The parameters a job leaves (its persistent ones, as the daemon writes them); its machine ends.
std::map<int, double> run_job(const std::string& program, const InterpreterSettings& settings,
                              std::vector<Eigen::Vector3d>* ends = nullptr) {
  std::istringstream in(program);
  GcodeInterpreter job(in, "job.ngc", settings);
  while (auto b = job.next_block())
    if (const auto* r = std::get_if<RapidMove>(&b->payload); r && ends) ends->push_back(r->end + b->modal.work_offset_mm);
  return job.persistent_parameters();
}

// As LinuxCNC's init: the next program starts in the system #5220 names (a job that selected G55 and
// ended without M2, an MDI G55), with the tool where it stood; G54's start_mm stays G54's.
TEST_F(ParameterFileTest, TheSelectedSystemCarriesToTheNextJob) {
  const fs::path file = dir_ / "nurbsd.var";
  write_parameter_file(file, run_job("G10 L2 P2 X100 Y200\nG55\n", {}));
  EXPECT_EQ(read_parameter_file(file).at(5220), 2.0);
  InterpreterSettings next;
  next.parameters = read_parameter_file(file);
  next.start_mm = Eigen::Vector3d(10, 20, 30);  // G54 (at 0): machine (10, 20, 30)
  std::vector<Eigen::Vector3d> ends;
  const auto left = run_job("G91 G0 X1\nG90 G0 X0 Y0\n", next, &ends);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(ends[0], Eigen::Vector3d(11, 20, 30));   // from where the tool stood
  EXPECT_EQ(ends[1], Eigen::Vector3d(100, 200, 30));  // X0 of G55
  EXPECT_EQ(left.at(5220), 2.0);
}

// M2 and M30 select G54 again (LinuxCNC's convert_stop), so the next program starts in G54.
TEST_F(ParameterFileTest, M2GoesBackToG54) {
  for (const char* end : {"M2", "M30"}) {
    InterpreterSettings next;
    next.parameters = run_job(std::string("G10 L2 P2 X100\nG55\nG0 X0\n") + end + "\n", {});
    EXPECT_EQ(next.parameters.at(5220), 1.0) << end;
    std::vector<Eigen::Vector3d> ends;
    run_job("G0 X0\n", next, &ends);
    ASSERT_EQ(ends.size(), 1u);
    EXPECT_EQ(ends[0], Eigen::Vector3d(0, 0, 0)) << end;
  }
}

TEST_F(ParameterFileTest, BadLinesNameTheirLine) {
  const fs::path file = dir_ / "bad.var";
  std::ofstream(file) << "# comment\n5221 1.5\n5222 x\n";
  try {
    read_parameter_file(file);
    FAIL() << "read a bad file";
  } catch (const ParameterFileError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.var:3: expected the value of #5222"), std::string::npos) << e.what();
  }
}

TEST_F(ParameterFileTest, AReplacedFileIsWholeOrOld) {
  const fs::path file = dir_ / "nurbsd.var";
  write_parameter_file(file, {{5221, 1.0}});
  // A failed write (the folder is gone) leaves nothing behind and throws.
  EXPECT_THROW(write_parameter_file(dir_ / "missing" / "nurbsd.var", {{5221, 2.0}}), ParameterFileError);
  write_parameter_file(file, {{5221, 3.0}, {5222, 4.0}});
  auto back = read_parameter_file(file);
  EXPECT_EQ(back.at(5221), 3.0);
  EXPECT_EQ(back.at(5222), 4.0);
}

}  // namespace
}  // namespace nurbsd::interp
