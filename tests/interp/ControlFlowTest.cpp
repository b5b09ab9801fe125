// O-word control flow, named parameters and Fanuc subprograms: the moves each program makes,
// counted and placed by hand, and the errors at their line and column.

#include <gtest/gtest.h>

#include <sstream>

#include "RunProgram.hpp"

namespace nurbsd::interp {
namespace {

using test::only;
using test::run;
using Eigen::Vector3d;

std::vector<double> xs(const std::string& program, const InterpreterSettings& s = {}) {
  std::vector<double> out;
  for (const auto& m : only<LinearMove>(run(program, s))) out.push_back(m.end.x());
  return out;
}

TEST(ControlFlow, WhileLoopCountsWithANamedParameter) {
  EXPECT_EQ(xs("F100\n#<i> = 1\no10 while [#<i> LE 3]\nG1 X#<i>\n#<i> = [#<i> + 1]\no10 endwhile\nG1 X9\n"),
            (std::vector<double>{1, 2, 3, 9}));
}

TEST(ControlFlow, DoWhileRunsItsBodyAtLeastOnce) {
  EXPECT_EQ(xs("F100\n#1 = 5\no1 do\nG1 X#1\n#1 = [#1 + 1]\no1 while [#1 LT 3]\n"), (std::vector<double>{5}));
}

TEST(ControlFlow, BreakAndContinue) {
  // continue skips X3, break leaves at 5.
  EXPECT_EQ(xs("F100\n#1 = 0\no1 while [1]\n#1 = [#1 + 1]\no2 if [#1 EQ 3]\no1 continue\no2 endif\n"
               "o3 if [#1 GT 4]\no1 break\no3 endif\nG1 X#1\no1 endwhile\nG1 X10\n"),
            (std::vector<double>{1, 2, 4, 10}));
}

TEST(ControlFlow, IfElseifElse) {
  const std::string program =
      "F100\no1 if [#1 EQ 1]\nG1 X1\no1 elseif [#1 EQ 2]\nG1 X2\no1 else\nG1 X3\no1 endif\nG1 X9\n";
  EXPECT_EQ(xs("#1=1\n" + program), (std::vector<double>{1, 9}));
  EXPECT_EQ(xs("#1=2\n" + program), (std::vector<double>{2, 9}));
  EXPECT_EQ(xs("#1=7\n" + program), (std::vector<double>{3, 9}));
}

TEST(ControlFlow, RepeatRunsItsBodyNTimes) {
  EXPECT_EQ(xs("F100\nG91\no5 repeat [3]\nG1 X2\no5 endrepeat\n"), (std::vector<double>{2, 4, 6}));
}

TEST(ControlFlow, SubroutineArgumentsLocalsAndReturnValue) {
  // #1 is the call's own argument; #<depth> is local to the sub; the caller's #1 comes back.
  const std::string program =
      "F100\n#1 = 7\n#<depth> = 100\n"
      "o<twice> sub\n#<depth> = [#1 * 2]\nG1 X#<depth>\no<twice> endsub [#<depth> + 1]\n"
      "o<twice> call [3]\nG1 X#<_value>\nG1 X#1\nG1 X#<depth>\nM2\n";
  EXPECT_EQ(xs(program), (std::vector<double>{6, 7, 7, 100}));
}

TEST(ControlFlow, ASubroutineMayFollowTheMainProgram) {
  EXPECT_EQ(xs("F100\no100 call [4]\nG1 X1\nM30\no100 sub\nG1 X#1\no100 endsub\n"), (std::vector<double>{4, 1}));
}

TEST(ControlFlow, RecursionStopsAtTheCallDepthLimit) {
  EXPECT_PROGRAM_ERROR("o1 sub\no1 call\no1 endsub\no1 call\n", 2, 1, "call depth limit");
}

TEST(ControlFlow, FanucSubprogramWithRepeats) {
  EXPECT_EQ(xs("F100\nG91\nM98 P1000 L3\nG1 X10\nM30\nO1000\nG1 X1\nM99\n"), (std::vector<double>{1, 2, 3, 13}));
}

TEST(ControlFlow, MixingFanucAndOwordSubroutinesIsRefused) {
  EXPECT_PROGRAM_ERROR("o100 sub\no100 endsub\nM98 P100\n", 3, 1, "M98 calls O100, an O-word sub");
}

TEST(ControlFlow, AnEndlessLoopIsRefusedAtItsLimit) {
  InterpreterSettings s;
  s.limits.max_iterations = 1000;
  std::istringstream in("o1 while [1]\no1 endwhile\n");
  GcodeInterpreter interpreter(in, "endless.ngc", s);
  try {
    while (interpreter.next_block()) {
    }
    FAIL() << "the endless loop ran out";
  } catch (const ProgramError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(e.message().find("more than 1000 loop iterations"), std::string::npos) << e.what();
  }
}

TEST(ControlFlow, UnclosedAndUnknownStatementsAreRefused) {
  EXPECT_PROGRAM_ERROR("o1 while [1]\nG0 X1\n", 1, 1, "the program ends inside O1 (a loop)");
  EXPECT_PROGRAM_ERROR("o<nothere> call\n", 1, 1, "subroutine O<NOTHERE> is not defined");
  EXPECT_PROGRAM_ERROR("o1 endwhile\n", 1, 1, "endwhile without its O1 while");
  EXPECT_PROGRAM_ERROR("o1 loop\n", 1, 4, "LOOP is not an O-word keyword");
  EXPECT_PROGRAM_ERROR("G0 X#<never>\n", 1, 5, "named parameter #<NEVER> is not defined");
}

TEST(ControlFlow, SkippedCodeIsNotEvaluated) {
  // A false branch may hold what would fail if it ran: it is only searched for its O-words.
  EXPECT_EQ(xs("F100\no1 if [0]\nG1 X[1/0] Q#<undefined>\no1 endif\nG1 X2\n"), (std::vector<double>{2}));
}

TEST(ControlFlow, ExpressionOperatorsFollowLinuxCncPrecedence) {
  EXPECT_EQ(xs("F1\nG1 X[2 + 3 * 2 ** 2]\nG1 X[7 MOD 3]\nG1 X[-7 MOD 3]\nG1 X[1 + 1 EQ 2]\nG1 X[0 OR 2 AND 3]\n"
               "G1 X[FIX[2.7] + FUP[2.1] + ROUND[2.5]]\nG1 X[EXISTS[#<a>]]\n"),
            (std::vector<double>{14, 1, 2, 1, 1, 8, 0}));
}

TEST(ControlFlow, DebugMessagesCarryParameterValues) {
  auto blocks = run("#<v> = 1.5\n(debug,v is #<v> and #1)\n(msg,plain #<v>)\n");
  auto messages = only<OperatorMessage>(blocks);
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(messages[0].text, "v is 1.500000 and 0.000000");
  EXPECT_EQ(messages[1].text, "plain #<v>");
}

}  // namespace
}  // namespace nurbsd::interp
