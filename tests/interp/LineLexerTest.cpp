// Lexing per RS274/NGC, checked word by word against values and columns counted by hand.

#include "interp/LineLexer.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "interp/ProgramError.hpp"

namespace nurbsd::interp {
namespace {

class LineLexerTest : public ::testing::Test {
 protected:
  LexedLine lex(const std::string& line, bool block_delete = true) {
    LexedLine out;
    lexer_.lex(line, where_, params_, block_delete, out);
    return out;
  }
  double value_of(const std::string& line) {
    LexedLine out = lex(line);
    EXPECT_EQ(out.words.size(), 1u) << line;
    return out.words.empty() ? 0.0 : out.words[0].value;
  }
  ProgramError error_of(const std::string& line) {
    try {
      lex(line);
    } catch (const ProgramError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for " << line;
    return ProgramError({}, "");
  }
  void expect_error(const std::string& line, int column, const std::string& text) {
    ProgramError e = error_of(line);
    EXPECT_EQ(e.where().line, 7) << e.what();
    EXPECT_EQ(e.where().column, column) << e.what();
    EXPECT_NE(e.message().find(text), std::string::npos) << e.what();
  }

  LineLexer lexer_;
  ParameterTable params_;
  SourceLocation where_{std::make_shared<const std::string>("p.ngc"), 7, 1};
};

TEST_F(LineLexerTest, WordsAreCaseInsensitiveWithTheirColumns) {
  LexedLine l = lex("g1 x1.5 Y-2");
  ASSERT_EQ(l.words.size(), 3u);
  EXPECT_EQ(l.words[0].letter, 'G');
  EXPECT_EQ(l.words[0].value, 1.0);
  EXPECT_EQ(l.words[0].column, 1);
  EXPECT_EQ(l.words[1].letter, 'X');
  EXPECT_EQ(l.words[1].value, 1.5);
  EXPECT_EQ(l.words[1].column, 4);
  EXPECT_EQ(l.words[2].value, -2.0);
  EXPECT_EQ(l.words[2].column, 9);
  EXPECT_EQ(l.words[2].text, "Y-2");
}

TEST_F(LineLexerTest, SpacesMayStandAnywhere) {
  LexedLine l = lex("G 0 1 X - 1 . 5\t");
  ASSERT_EQ(l.words.size(), 2u);
  EXPECT_EQ(l.words[0].value, 1.0);
  EXPECT_EQ(l.words[1].value, -1.5);
  EXPECT_EQ(l.words[1].column, 7);
  EXPECT_EQ(l.words[1].text, "X-1.5");
}

TEST_F(LineLexerTest, NumbersInAllTheirForms) {
  EXPECT_EQ(value_of("X.5"), 0.5);
  EXPECT_EQ(value_of("X5."), 5.0);
  EXPECT_EQ(value_of("X+3"), 3.0);
  EXPECT_EQ(value_of("X007"), 7.0);
  EXPECT_DOUBLE_EQ(value_of("G06.2"), value_of("G6.2"));
}

TEST_F(LineLexerTest, CommentsAreSkipped) {
  LexedLine l = lex("G1 (move x) X2 ; the rest X9");
  ASSERT_EQ(l.words.size(), 2u);
  EXPECT_EQ(l.words[1].value, 2.0);
  EXPECT_EQ(l.words[1].column, 13);
  EXPECT_TRUE(lex("(only a comment)").empty());
  EXPECT_TRUE(lex("; only a comment").empty());
  EXPECT_TRUE(lex("   ").empty());
}

TEST_F(LineLexerTest, BlockDeleteFollowsTheSwitch) {
  EXPECT_TRUE(lex("/G1 X1").block_deleted);
  LexedLine kept = lex(" / G1 X1", false);
  EXPECT_FALSE(kept.block_deleted);
  EXPECT_EQ(kept.words.size(), 2u);
}

TEST_F(LineLexerTest, LineNumbersAreDropped) {
  LexedLine l = lex("N0010 G1 X1");
  ASSERT_EQ(l.words.size(), 2u);
  EXPECT_EQ(l.words[0].letter, 'G');
}

TEST_F(LineLexerTest, PercentDelimiter) {
  EXPECT_TRUE(lex("%").percent);
  EXPECT_TRUE(lex(" % (start)").percent);
}

TEST_F(LineLexerTest, ParametersAreReadWhereANumberMayStand) {
  params_.set(10, 290);
  params_.set(1, 10);
  EXPECT_EQ(value_of("F#10"), 290.0);
  EXPECT_EQ(value_of("F##1"), 290.0);
  EXPECT_EQ(value_of("F-#10"), -290.0);
  EXPECT_EQ(value_of("F#[5*2]"), 290.0);
  EXPECT_EQ(value_of("X#77"), 0.0);  // never set: reads 0
}

TEST_F(LineLexerTest, ParameterSettingsAreCollectedNotApplied) {
  LexedLine l = lex("#1=5 X#1 #2 = [#1 + 1]");
  ASSERT_EQ(l.words.size(), 1u);
  EXPECT_EQ(l.words[0].value, 0.0);
  ASSERT_EQ(l.assignments.size(), 2u);
  EXPECT_EQ(l.assignments[0].target.index, 1);
  EXPECT_EQ(l.assignments[0].value, 5.0);
  EXPECT_EQ(l.assignments[1].target.index, 2);
  EXPECT_EQ(l.assignments[1].value, 1.0);  // #1 is still 0 while the line is read
  EXPECT_EQ(l.assignments[1].column, 10);
}

TEST_F(LineLexerTest, ExpressionsWithPrecedence) {
  EXPECT_EQ(value_of("X[1+2*3]"), 7.0);
  EXPECT_EQ(value_of("X[[1+2]*3]"), 9.0);
  EXPECT_EQ(value_of("X[10/4-1]"), 1.5);
  EXPECT_EQ(value_of("X[8-2-1]"), 5.0);
  EXPECT_EQ(value_of("X[8/2/2]"), 2.0);
  EXPECT_EQ(value_of("X-[2]"), -2.0);
  params_.set(1, 3);
  EXPECT_EQ(value_of("X[#1 * 2 + 0.5]"), 6.5);
}

TEST_F(LineLexerTest, FunctionsWorkInDegrees) {
  EXPECT_NEAR(value_of("XSIN[30]"), 0.5, 1e-15);
  EXPECT_NEAR(value_of("XCOS[60]"), 0.5, 1e-15);
  EXPECT_NEAR(value_of("XTAN[45]"), 1.0, 1e-15);
  EXPECT_NEAR(value_of("XATAN[1]/[1]"), 45.0, 1e-13);
  EXPECT_NEAR(value_of("XATAN[1]/[-1]"), 135.0, 1e-13);
  EXPECT_NEAR(value_of("XATAN[-1]/[0]"), -90.0, 1e-13);
  EXPECT_EQ(value_of("XSQRT[16]"), 4.0);
  EXPECT_EQ(value_of("XABS[-3]"), 3.0);
  EXPECT_EQ(value_of("X[ABS[-3]+SQRT[4]]"), 5.0);
  EXPECT_NEAR(value_of("x sin [ 30 ]"), 0.5, 1e-15);
}

TEST_F(LineLexerTest, LinuxCncOperatorsAndFunctions) {
  EXPECT_EQ(value_of("X[2**3**2]"), 64.0);  // left to right, as LinuxCNC
  EXPECT_EQ(value_of("X[1 + 2 GT 2 AND 1]"), 1.0);
  EXPECT_EQ(value_of("X[3 EQ 3.00001]"), 1.0);  // EQ within LinuxCNC's 1e-4
  EXPECT_EQ(value_of("X[1 XOR 1]"), 0.0);
  EXPECT_NEAR(value_of("X[EXP[1]]"), 2.718281828459045, 1e-15);
  EXPECT_NEAR(value_of("X[LN[EXP[2]]]"), 2.0, 1e-15);
  EXPECT_NEAR(value_of("XASIN[1]"), 90.0, 1e-13);
  EXPECT_EQ(value_of("X[FIX[-1.5]]"), -2.0);
  EXPECT_EQ(value_of("X[FUP[-1.5]]"), -1.0);
  params_.set_named("DEPTH", 4);
  EXPECT_EQ(value_of("X#<depth>"), 4.0);
  EXPECT_EQ(value_of("X#< d e p t h >"), 4.0);  // spaces and case do not count
  EXPECT_EQ(value_of("X[EXISTS[#<depth>] + EXISTS[#<width>] + EXISTS[#5602] + EXISTS[#5603]]"), 2.0);
}

TEST_F(LineLexerTest, OwordStatements) {
  LexedLine l = lex("o<Drill Hole> call [1] [2+3]");
  ASSERT_TRUE(l.oword);
  EXPECT_EQ(l.oword->label, "<DRILLHOLE>");
  EXPECT_EQ(l.oword->keyword, OwordKeyword::call);
  EXPECT_EQ(l.oword->arguments, (std::vector<double>{1, 5}));
  l = lex("N20 O0100 WHILE [1 LT 2]");
  ASSERT_TRUE(l.oword);
  EXPECT_EQ(l.oword->label, "100");
  EXPECT_EQ(l.oword->keyword, OwordKeyword::while_loop);
  EXPECT_EQ(l.oword->arguments, (std::vector<double>{1}));
  // Skipped code: the statement only, values not evaluated (here one would fail).
  LexedLine skipped;
  lexer_.lex("o7 if [1/0]", where_, params_, true, skipped, LineLexer::Mode::ControlOnly);
  ASSERT_TRUE(skipped.oword);
  EXPECT_EQ(skipped.oword->keyword, OwordKeyword::if_branch);
  EXPECT_FALSE(skipped.oword->evaluated);
}

TEST_F(LineLexerTest, ErrorsPointAtTheOffendingCharacter) {
  expect_error("G1 (open", 4, "comment is not closed");
  expect_error("G1 (a (b) c)", 7, "comments do not nest");
  expect_error("O100 SUBB", 6, "SUBB is not an O-word keyword");
  expect_error("G1 o1 X1", 4, "an O-word must be the first word on its line");
  expect_error("G1 XACOS[2]", 5, "ACOS of 2: expected a value from -1 to 1");
  expect_error("X[5 DIV 2]", 5, "DIV is not an operator");
  expect_error("X[1+2", 6, "expected ']'");
  expect_error("X[1/0]", 4, "division by zero");
  expect_error("X SQRT[-4]", 3, "SQRT of a negative number");
  expect_error("X#0", 3, "parameter number #0 does not exist");
  expect_error("X#5603", 3, "parameter number #5603 does not exist");
  expect_error("X#1.5", 3, "parameter number #1.5 does not exist");
  expect_error("X#<depth>", 2, "named parameter #<DEPTH> is not defined");
  expect_error("#1 X5", 4, "expected '=' after the parameter");
  expect_error("G1 $", 4, "unexpected '$'");
  expect_error("G1 %", 4, "'%' must stand alone");
  expect_error("G1 X", 5, "X has no value");
  expect_error("G1 XY1", 4, "X has no value");
  expect_error("XATAN[1]", 9, "ATAN[y]/[x]");
  expect_error("X1.2.3", 5, "unexpected '.'");
  expect_error("G1 N10", 4, "line number N must be the first word");
  expect_error("X" + std::string(70, '[') + "1", 66, "nested too deeply");
}

}  // namespace
}  // namespace nurbsd::interp
