// Program-directory confinement, with real files and symbolic links in a temp directory.
#include "tools/nurbsd/ProgramPath.hpp"

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "tests/tools/nurbsd/TempDirectory.hpp"

namespace nurbsd::daemon {
namespace {

namespace fs = std::filesystem;

class ProgramPathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    programs_ = temp_.path() / "programs";
    temp_.write("programs/part.ngc", "G1 X1\n");
    temp_.write("programs/cell/fixture.ngc", "G1 Y1\n");
    temp_.write("secret.ngc", "G1 Z-100\n");  // outside the program directory
    temp_.write("programs-evil/x.ngc", "G0 Z0\n");  // a sibling sharing the directory's name as prefix
  }

  std::string refusal(const std::string& relative) const { return ProgramPath(programs_).read(relative).error; }

  test::TempDirectory temp_;
  fs::path programs_;
};

TEST_F(ProgramPathTest, ReadsAFileInsideTheDirectory) {
  const ProgramRead read = ProgramPath(programs_).read("part.ngc");
  ASSERT_EQ(read.error, "");
  EXPECT_EQ(read.program.name, "part.ngc");
  EXPECT_EQ(read.program.text, "G1 X1\n");
  EXPECT_EQ(read.program.file, fs::canonical(programs_ / "part.ngc"));
}

TEST_F(ProgramPathTest, ReadsFilesInSubdirectories) {
  const ProgramRead read = ProgramPath(programs_).read("cell/fixture.ngc");
  ASSERT_EQ(read.error, "");
  EXPECT_EQ(read.program.text, "G1 Y1\n");
  EXPECT_EQ(ProgramPath(programs_).read("./cell//fixture.ngc").error, "");
}

TEST_F(ProgramPathTest, RefusesAbsolutePathsEvenInside) {
  EXPECT_NE(refusal((programs_ / "part.ngc").string()).find("absolute paths are refused"), std::string::npos);
  EXPECT_NE(refusal("/etc/passwd").find("absolute paths are refused"), std::string::npos);
}

TEST_F(ProgramPathTest, RefusesDotDotEvenWhenItStaysInside) {
  EXPECT_NE(refusal("../secret.ngc").find("'..' is refused"), std::string::npos);
  EXPECT_NE(refusal("cell/../part.ngc").find("'..' is refused"), std::string::npos);
  EXPECT_NE(refusal("cell/../../secret.ngc").find("'..' is refused"), std::string::npos);
}

TEST_F(ProgramPathTest, FollowsSymlinksThatStayInside) {
  fs::create_symlink("cell/fixture.ngc", programs_ / "alias.ngc");
  fs::create_directory_symlink("cell", programs_ / "current");
  EXPECT_EQ(ProgramPath(programs_).read("alias.ngc").program.text, "G1 Y1\n");
  EXPECT_EQ(ProgramPath(programs_).read("current/fixture.ngc").program.text, "G1 Y1\n");
}

TEST_F(ProgramPathTest, RefusesSymlinksLeadingOutside) {
  fs::create_symlink(temp_.path() / "secret.ngc", programs_ / "absolute-link.ngc");
  fs::create_symlink("../secret.ngc", programs_ / "relative-link.ngc");
  fs::create_directory_symlink(temp_.path(), programs_ / "up");
  fs::create_directory_symlink(temp_.path() / "programs-evil", programs_ / "sibling");
  fs::create_symlink("/etc/passwd", programs_ / "passwd");
  for (const char* name : {"absolute-link.ngc", "relative-link.ngc", "up/secret.ngc", "sibling/x.ngc", "passwd"}) {
    EXPECT_NE(refusal(name).find("leads outside the program directory"), std::string::npos) << name;
  }
}

TEST_F(ProgramPathTest, JudgesByTheRealPathOfTheDirectory) {
  // The program directory itself given through a symlink: its real path is what counts.
  fs::create_directory_symlink(programs_, temp_.path() / "link-to-programs");
  const ProgramPath through_link(temp_.path() / "link-to-programs");
  EXPECT_EQ(through_link.directory(), fs::canonical(programs_));
  EXPECT_EQ(through_link.read("part.ngc").error, "");
  fs::create_symlink("../link-to-programs/../secret.ngc", programs_ / "trick.ngc");
  EXPECT_NE(through_link.read("trick.ngc").error.find("leads outside"), std::string::npos);
}

TEST_F(ProgramPathTest, RefusesMissingFilesDanglingLinksAndNonFiles) {
  fs::create_symlink("nowhere.ngc", programs_ / "dangling.ngc");
  ASSERT_EQ(::mkfifo((programs_ / "pipe").c_str(), 0600), 0);
  EXPECT_NE(refusal("missing.ngc").find("No such file or directory"), std::string::npos);
  EXPECT_NE(refusal("dangling.ngc").find("No such file or directory"), std::string::npos);
  EXPECT_NE(refusal("cell").find("not a regular file"), std::string::npos);
  EXPECT_NE(refusal("pipe").find("not a regular file"), std::string::npos);
  EXPECT_NE(refusal("").find("no path given"), std::string::npos);
}

TEST_F(ProgramPathTest, ErrorsNameTheProgram) {
  EXPECT_EQ(refusal("../secret.ngc").rfind("program '../secret.ngc': ", 0), 0u);
}

TEST(ProgramPath, RefusesAMissingDirectory) {
  test::TempDirectory temp;
  EXPECT_THROW(ProgramPath(temp.path() / "absent"), std::runtime_error);
  temp.write("file", "x");
  EXPECT_THROW(ProgramPath(temp.path() / "file"), std::runtime_error);
}

}  // namespace
}  // namespace nurbsd::daemon
