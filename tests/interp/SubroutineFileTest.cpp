// Subroutines in files of their own (InterpreterSettings::subroutine_path, LinuxCNC's
// SUBROUTINE_PATH): what each call runs, which file and line every block and error names, and what
// is not looked up. The expectations are the files' own text, counted by hand.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "RunProgram.hpp"

namespace nurbsd::interp {
namespace {

namespace fs = std::filesystem;
using test::only;

// A folder of subroutine files, removed after the test.
class SubroutineFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("nurbsd-subfiles-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "subs");
    fs::create_directories(dir_ / "more");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  InterpreterSettings settings() const {
    InterpreterSettings s;
    s.subroutine_path = SubroutinePath({dir_ / "subs", dir_ / "more"});
    return s;
  }
  std::vector<MotionBlock> run(const std::string& program) { return test::run(program, settings()); }
  // The program's error, which must stand in `file` at `line` and say `text`.
  void expect_error(const std::string& program, const fs::path& file, int line, const std::string& text) {
    const ProgramError e = error_of(program);
    EXPECT_EQ(e.where().file_name(), file.string()) << e.what();
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(e.message().find(text), std::string::npos) << e.what();
  }
  ProgramError error_of(const std::string& program) { return test::error_of(program, settings()); }

  fs::path dir_;
};

std::vector<double> xs(const std::vector<MotionBlock>& blocks) {
  std::vector<double> out;
  for (const auto& m : only<LinearMove>(blocks)) out.push_back(m.end.x());
  return out;
}

TEST_F(SubroutineFiles, ACallRunsTheFileWithItsArgumentsAndComesBack) {
  write("subs/square.ngc", "o<square> sub\nG1 X#1\nG1 X[#1 * 2]\no<square> endsub [#1 + 1]\nM2\n");
  EXPECT_EQ(xs(run("F100\no<square> call [3]\nG1 X#<_value>\no<square> call [5]\nG1 X1\nM2\n")),
            (std::vector<double>{3, 6, 4, 5, 10, 1}));
}

TEST_F(SubroutineFiles, BlocksNameTheFileAndItsLinesAndUnderscoreLineCountsThere) {
  const fs::path sub = write("subs/rm400.ngc", "(a first comment line)\no<rm400> sub\n(DEBUG,sub line #<_line>)\n"
                                               "G1 X1\no<rm400> endsub\n");
  const auto blocks = run("F100\n\n\no<RM400> call\n(DEBUG,main line #<_line>)\nM2\n");
  const auto messages = only<OperatorMessage>(blocks);
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(messages[0].text, "sub line 3.000000");
  EXPECT_EQ(messages[1].text, "main line 5.000000");
  ASSERT_EQ(blocks.size(), 4u);  // message, move, message, M2
  EXPECT_EQ(blocks[1].source.file_name(), sub.string());
  EXPECT_EQ(blocks[1].source.line, 4);
  EXPECT_EQ(blocks[2].source.file_name(), "test.ngc");
  EXPECT_EQ(blocks[2].source.line, 5);
}

TEST_F(SubroutineFiles, AnErrorInTheFileNamesItsFileLineAndColumn) {
  const fs::path sub = write("subs/bad.ngc", "o<bad> sub\nG1 X1\nG0 X2 Q5\no<bad> endsub\n");
  const ProgramError e = error_of("F100\no<bad> call\nM2\n");
  EXPECT_EQ(e.where().file_name(), sub.string());
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 7);
  EXPECT_EQ(std::string(e.what()).rfind(sub.string() + ":3:7: error: Q5 is not used", 0), 0u) << e.what();
}

TEST_F(SubroutineFiles, ASubroutineNotFoundNamesTheCallAndTheDirectoriesSearched) {
  const ProgramError e = error_of("F100\nG1 X1\n  o<nowhere> call\nM2\n");
  EXPECT_EQ(e.where().file_name(), "test.ngc");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 3);
  EXPECT_NE(e.message().find("no nowhere.ngc is in '" + (dir_ / "subs").string() + "', '" + (dir_ / "more").string() + "'"),
            std::string::npos)
      << e.what();
}

TEST_F(SubroutineFiles, TheFirstDirectoryThatHoldsTheFileWins) {
  write("more/both.ngc", "o<both> sub\nG1 X2\no<both> endsub\n");
  write("more/second.ngc", "o<second> sub\nG1 X3\no<second> endsub\n");
  write("subs/both.ngc", "o<both> sub\nG1 X1\no<both> endsub\n");
  EXPECT_EQ(xs(run("F100\no<both> call\no<second> call\nM2\n")), (std::vector<double>{1, 3}));
}

TEST_F(SubroutineFiles, NamesAreLowerCasedAsLinuxCncReadsThem) {
  write("subs/Upper.ngc", "o<upper> sub\nG1 X1\no<upper> endsub\n");
  write("subs/lower.ngc", "o<lower> sub\nG1 X2\no<lower> endsub\n");
  EXPECT_EQ(xs(run("F100\nO<LOWER> call\nM2\n")), (std::vector<double>{2}));
  EXPECT_NE(error_of("F100\no<Upper> call\nM2\n").message().find("no upper.ngc is in"), std::string::npos);
}

TEST_F(SubroutineFiles, AProgramCannotNameAPath) {
  // Files that a path from a subroutine directory would reach: none of them is read.
  write("outside.ngc", "o<outside> sub\nG1 X9\no<outside> endsub\n");
  fs::create_directories(dir_ / "subs" / "inner");
  write("subs/inner/deep.ngc", "o<deep> sub\nG1 X9\no<deep> endsub\n");
  for (const std::string name : {"../outside", "inner/deep", "/etc/passwd", "~/x", "$HOME", ".hidden"}) {
    const ProgramError e = error_of("F100\nG1 X1\no<" + name + "> call\nM2\n");
    EXPECT_EQ(e.where().line, 3) << e.what();
    EXPECT_EQ(e.where().column, 1) << e.what();
    EXPECT_NE(e.message().find("a program cannot name a path"), std::string::npos) << e.what();
  }
  // The same names as the program's own subroutines are only labels.
  EXPECT_EQ(xs(run("F100\no<inner/deep> call\nM2\no<inner/deep> sub\nG1 X4\no<inner/deep> endsub\n")),
            (std::vector<double>{4}));
}

TEST_F(SubroutineFiles, ASubroutineFileCallsAnother) {
  // LinuxCNC's sub-call-from-sub, with the arguments each receives shown.
  write("subs/caller.ngc", "o<caller> sub\n(DEBUG,caller #1 #2)\no<helper> call [#1 + 3] [#2 * 2]\n"
                           "(DEBUG,caller again #1)\no<caller> endsub\nM2\n");
  write("more/helper.ngc", "o<helper> sub\n(DEBUG,helper #1 #2)\nG1 X#1 Y#2\no<helper> endsub\nM2\n");
  const auto blocks = run("F100\no<caller> call [1] [2]\no<helper> call [7] [8]\nM2\n");
  std::vector<std::string> texts;
  for (const auto& m : only<OperatorMessage>(blocks)) texts.push_back(m.text);
  EXPECT_EQ(texts, (std::vector<std::string>{"caller 1.000000 2.000000", "helper 4.000000 4.000000",
                                              "caller again 1.000000", "helper 7.000000 8.000000"}));
  EXPECT_EQ(xs(blocks), (std::vector<double>{4, 7}));
}

TEST_F(SubroutineFiles, ADefinitionInsideTheFilesSubroutineIsRefusedThere) {
  // LinuxCNC's nested-sub-error.
  const fs::path sub = write("subs/nested.ngc", "o<nested> sub\no100 sub\n(DEBUG,inner)\no100 endsub\n"
                                                "o100 call\no<nested> endsub\nM2\n");
  expect_error("o<nested> call [7]\nM2\n", sub, 2, "O100 is defined inside a subroutine");
}

TEST_F(SubroutineFiles, ASubroutineFileDoesNotReadOnForALaterDefinitionButTheProgramDoes) {
  // LinuxCNC's nested-sub-in-file-error: o200 stands after the file's endsub; no 200.ngc.
  const fs::path sub = write("subs/sequential.ngc", "o<sequential> sub\n(DEBUG,sequential #1)\no200 call\n"
                                                    "o<sequential> endsub\n\no200 sub\nG1 X5\no200 endsub\nM2\n");
  expect_error("o<sequential> call [7]\nM2\n", sub, 3,
               "subroutine O200 is not defined before this call, and no 200.ngc is in");
  // A file's subroutine may call one the program defined before the call; the program itself may
  // define one after its own call.
  write("subs/calls200.ngc", "o<calls200> sub\no200 call\no<calls200> endsub\n");
  EXPECT_EQ(xs(run("F100\no200 sub\nG1 X6\no200 endsub\no<calls200> call\no300 call\nM2\no300 sub\nG1 X7\n"
                   "o300 endsub\n")),
            (std::vector<double>{6, 7}));
  EXPECT_NE(error_of("F100\no<calls200> call\nM2\no200 sub\no200 endsub\n").message().find("not defined before this call"),
            std::string::npos);
}

TEST_F(SubroutineFiles, OnlyTheFilesOwnSubroutineIsTakenFromIt) {
  // LinuxCNC reads past o<beside> to o<withhelper> without defining it: the call finds neither a
  // definition nor beside.ngc.
  const fs::path sub = write("subs/withhelper.ngc", "o<beside> sub\nG1 X8\no<beside> endsub\n"
                                                    "o<withhelper> sub\no<beside> call\no<withhelper> endsub\n");
  expect_error("F100\no<withhelper> call\nM2\n", sub, 5,
               "subroutine O<BESIDE> is not defined before this call, and no beside.ngc is in");
}

TEST_F(SubroutineFiles, AFileWithoutItsSubroutineOrItsEndsubIsAnError) {
  const fs::path wrong = write("subs/wrong.ngc", "o<other> sub\nG1 X1\no<other> endsub\n");
  expect_error("F100\nG1 X0\no<wrong> call\nM2\n", "test.ngc", 3, wrong.string() + " has no O<WRONG> sub");
  const fs::path open = write("subs/open.ngc", "o<open> sub\nG1 X1\nG1 X2\n");
  expect_error("F100\no<open> call\nM2\n", open, 3,
               "ends inside O<OPEN> (called at test.ngc line 2): it has no O<OPEN> endsub");
}

TEST_F(SubroutineFiles, TheFileIsFoundBeforeALaterDefinitionAndTheTwoClash) {
  // LinuxCNC looks for the file first; the program's own definition then defines it a second time.
  const fs::path sub = write("subs/twice.ngc", "o<twice> sub\nG1 X1\no<twice> endsub\n");
  expect_error("F100\no<twice> call\no<twice> sub\nG1 X2\no<twice> endsub\nM2\n", "test.ngc", 3,
               "defined twice (first at " + sub.string() + " line 1)");
}

TEST_F(SubroutineFiles, CallsInALoopReadTheFileAgainAndCountOnlyTheProgramsLines) {
  write("subs/step.ngc", "o<step> sub\nG91 G1 X1\no<step> endsub\n");
  std::istringstream in("F100\n#1 = 0\no1 while [#1 LT 500]\no<step> call\n#1 = [#1 + 1]\no1 endwhile\nM2\n");
  GcodeInterpreter interpreter(in, "loop.ngc", settings());
  int moves = 0;
  while (auto block = interpreter.next_block()) moves += std::holds_alternative<LinearMove>(block->payload);
  EXPECT_EQ(moves, 500);
  EXPECT_NEAR(interpreter.position().x(), 500.0, 1e-9);
  EXPECT_EQ(interpreter.lines_read(), 7);
}

TEST_F(SubroutineFiles, WithoutAPathNothingIsLookedUp) {
  write("subs/here.ngc", "o<here> sub\nG1 X1\no<here> endsub\n");
  const ProgramError e = test::error_of("F100\no<here> call\nM2\n");
  EXPECT_NE(e.message().find("not defined in this program, and there is no subroutine path to look for here.ngc in"),
            std::string::npos)
      << e.what();
}

TEST_F(SubroutineFiles, M98FindsAFanucSubprogramFile) {
  write("subs/100.ngc", "O100\nG91 G1 X1\nM99\n");
  EXPECT_EQ(xs(run("F100\nM98 P100 L3\nG90 G1 X0\nM2\n")), (std::vector<double>{1, 2, 3, 0}));
}

}  // namespace
}  // namespace nurbsd::interp
