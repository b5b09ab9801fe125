// Every error class of the interpreter outside arcs and NURBS: line, column and message.

#include <gtest/gtest.h>

#include <sstream>

#include "RunProgram.hpp"
#include "interp/ProgramCheck.hpp"

namespace nurbsd::interp {
namespace {

TEST(ProgramError, WhatIsTheEditorLine) {
  ProgramError e = test::error_of("G0 X1\n  G93 X2\n");
  EXPECT_EQ(std::string(e.what()),
            "test.ngc:2:3: error: G93 (inverse time feed) is not supported: only G94 (feed per minute)");
}

TEST(ProgramError, RefusedAndUnknownCodes) {
  EXPECT_PROGRAM_ERROR("G93 G1 X1 F1\n", 1, 1, "G93 (inverse time feed) is not supported");
  EXPECT_PROGRAM_ERROR("G1 G95 X1 F1\n", 1, 4, "G95 (feed per revolution) is not supported");
  EXPECT_PROGRAM_ERROR("G19 G42 X1\n", 1, 5, "G42 works in the G17 (XY) and G18 (ZX) planes, not in G19");
  EXPECT_PROGRAM_ERROR("G0 X0\nG84 X1 Y1 Z-1 R1\n", 2, 1, "G84 (tapping cycle) needs the feed synchronised with the spindle");
  EXPECT_PROGRAM_ERROR("G86 X1 Y1 Z-1 R1 P1\n", 1, 1, "G86 (boring cycle) stops, orients or restarts the spindle");
  EXPECT_PROGRAM_ERROR("G76 P1 Z-1\n", 1, 1, "G76 (threading) is not supported");
  EXPECT_PROGRAM_ERROR("G43.2 H1\n", 1, 1, "G43.2 (additional tool length offset) is not supported");
  EXPECT_PROGRAM_ERROR("G10 L3 P1\n", 1, 5, "G10 L3 does not exist");
  EXPECT_PROGRAM_ERROR("G92\n", 1, 1, "G92 needs axis words");
  EXPECT_PROGRAM_ERROR("G5 X1 Y1 I1 J1 P1 Q1\n", 1, 1, "G5 (spline) is not supported");
  EXPECT_PROGRAM_ERROR("G0 X0\nG2.2 X1 Y1 P1\n", 2, 1, "G2.2 is not a G code of RS274/NGC, Fanuc or LinuxCNC");
  EXPECT_PROGRAM_ERROR("G1.25 X1\n", 1, 1, "G1.25 is not a G code");
  EXPECT_PROGRAM_ERROR("G-1\n", 1, 1, "G-1 is not a G code");
  EXPECT_PROGRAM_ERROR("M61\n", 1, 1, "M61 needs Q, the number of the tool in the spindle");
  EXPECT_PROGRAM_ERROR("M66 P0 L3\n", 1, 1, "M66 (waiting on inputs, analog outputs) is not supported");
  EXPECT_PROGRAM_ERROR("M62\n", 1, 1, "M62 needs P, the output number");
  EXPECT_PROGRAM_ERROR("M64 P1.5\n", 1, 5, "output number: P1.5 is out of range");
  EXPECT_PROGRAM_ERROR("M98\n", 1, 1, "M98 needs P");
  EXPECT_PROGRAM_ERROR("M101\n", 1, 1, "M101 (user-defined M code) is not supported");
  EXPECT_PROGRAM_ERROR("M3.5\n", 1, 1, "M3.5 is not an M code");
  EXPECT_PROGRAM_ERROR("M47\n", 1, 1, "M47 is not a supported M code");
  EXPECT_PROGRAM_ERROR("G0 X1\no100\n", 2, 1, "subprogram O100 has no M99 to end it");
}

TEST(ProgramError, WordsThatAreNotOurs) {
  EXPECT_PROGRAM_ERROR("G0 X1 A20\n", 1, 7, "axis A is not supported: this interpreter drives X Y Z");
  EXPECT_PROGRAM_ERROR("G1 X1 F1 D2\n", 1, 10, "D2 is not used by any code on this line");
  EXPECT_PROGRAM_ERROR("E5\n", 1, 1, "E is not a word of RS274/NGC");
  EXPECT_PROGRAM_ERROR("G0 X1 I5\n", 1, 7, "I5 is not used by any code on this line");
  EXPECT_PROGRAM_ERROR("G1 X1 F60 L3\n", 1, 11, "L3 is not used by any code on this line");
  EXPECT_PROGRAM_ERROR("G64 Q0.1\n", 1, 5, "Q0.1 is not used by any code on this line");
}

TEST(ProgramError, ModalGroupsAndRepeatedWords) {
  EXPECT_PROGRAM_ERROR("G0 G1 X1\n", 1, 4, "G0 and G1 are both in the motion group");
  EXPECT_PROGRAM_ERROR("G17 G18\n", 1, 5, "G17 and G18 are both in the plane group");
  EXPECT_PROGRAM_ERROR("G90 G91\n", 1, 5, "distance mode group");
  EXPECT_PROGRAM_ERROR("G20 G21\n", 1, 5, "units group");
  EXPECT_PROGRAM_ERROR("G54 G55\n", 1, 5, "work offset group");
  EXPECT_PROGRAM_ERROR("M3 M5\n", 1, 4, "M3 and M5 are both in the spindle group");
  EXPECT_PROGRAM_ERROR("M0 M2\n", 1, 4, "stopping group");
  EXPECT_PROGRAM_ERROR("M7 M8 M9\n", 1, 7, "coolant group");
  EXPECT_PROGRAM_ERROR("G0 X1 X2\n", 1, 7, "X appears twice on the line (first as X1)");
  EXPECT_PROGRAM_ERROR("G4 G64 P1\n", 1, 8, "P1 is wanted by both G4 and G64");
}

TEST(ProgramError, ModalStateAndValues) {
  EXPECT_PROGRAM_ERROR("X1\n", 1, 1, "X1 with no motion mode active");
  EXPECT_PROGRAM_ERROR("G0 X0\nG80\nY2\n", 3, 1, "Y2 with no motion mode active");
  EXPECT_PROGRAM_ERROR("G80 X1\n", 1, 1, "G80 cancels motion: axis words cannot go with it");
  EXPECT_PROGRAM_ERROR("G1 X1\n", 1, 1, "G1 needs a feed rate");
  EXPECT_PROGRAM_ERROR("G1 F-5\n", 1, 4, "feed rate F-5 is negative");
  EXPECT_PROGRAM_ERROR("S-1\n", 1, 1, "spindle speed S-1 is negative");
  EXPECT_PROGRAM_ERROR("T1.5\n", 1, 1, "tool number: T1.5 is out of range");
  EXPECT_PROGRAM_ERROR("G4\n", 1, 1, "G4 needs P, the dwell time in seconds");
  EXPECT_PROGRAM_ERROR("G4 P-1\n", 1, 4, "dwell time P-1 is negative");
  EXPECT_PROGRAM_ERROR("G64 P-1\n", 1, 5, "blend tolerance P-1 is negative");
  EXPECT_PROGRAM_ERROR("G56\n", 1, 1, "work offset G56 is not defined in the machine file");
  EXPECT_PROGRAM_ERROR("G43 H3\n", 1, 5, "tool 3 is not in the machine's tool table");
  EXPECT_PROGRAM_ERROR("T4 M6\nG43\n", 2, 1, "tool 4 is not in the machine's tool table");
  EXPECT_PROGRAM_ERROR("G0 X[1/0]\n", 1, 7, "division by zero");
  EXPECT_PROGRAM_ERROR("G0 X1\n" + std::string(70000, ' ') + "\n", 2, 1, "line is longer than 65536 characters");
}

TEST(ProgramError, ErrorsAreStickyAndStopTheProgram) {
  std::istringstream in("G0 X1\nG0 Q1\nG0 X2\n");
  GcodeInterpreter interpreter(in, "p.ngc");
  ASSERT_TRUE(interpreter.next_block());
  EXPECT_THROW(interpreter.next_block(), ProgramError);
  EXPECT_THROW(interpreter.next_block(), ProgramError);
}

TEST(ProgramCheck, ReportsTheFirstErrorAndNoMotion) {
  std::istringstream bad("G0 X1\nG1 X2 F100\nG2.2 X3\nG99\n");
  ProgramCheck check = check_program(bad, "bad.ngc");
  ASSERT_FALSE(check.ok());
  EXPECT_EQ(check.error->where().line, 3);
  EXPECT_EQ(check.error->where().column, 1);
  EXPECT_EQ(check.error->where().file_name(), "bad.ngc");

  std::istringstream good("G0 X1\nG1 X2 F100\nM2\n");
  ProgramCheck ok = check_program(good, "good.ngc");
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(ok.blocks, 3u);
  EXPECT_EQ(ok.lines, 3u);
}

}  // namespace
}  // namespace nurbsd::interp
