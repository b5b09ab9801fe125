// The machine codes of a program checked at load against the machine (check_program with the machine
// file's settings): every code the machine cannot do is refused at its file:line:col, the first one
// only, and the same program passes on a machine that can. Without machine settings (the interpreter
// alone) the codes are not checked.

#include <gtest/gtest.h>

#include <sstream>

#include "interp/ProgramCheck.hpp"

namespace nurbsd::interp {
namespace {

InterpreterSettings mill(bool required_for_feed = false) {
  InterpreterSettings s;
  s.tools = {{1, Tool{{0.0, 0.0, 50.0}, 6.0}}, {2, Tool{{0.0, 0.0, 75.0}, 3.0}}};
  MachineCodeSettings codes;
  codes.spindle = SpindleRange{500.0, 24000.0, required_for_feed};
  codes.flood = true;
  codes.digital_outputs = 2;
  s.machine_codes = codes;
  return s;
}

InterpreterSettings no_spindle() {
  InterpreterSettings s = mill();
  s.machine_codes->spindle.reset();
  return s;
}

ProgramCheck check(const std::string& text, const InterpreterSettings& settings) {
  std::istringstream in(text);
  return check_program(in, "mill.ngc", settings);
}

// The error's editor line: file:line:col: error: message.
std::string error_line(const std::string& text, const InterpreterSettings& settings) {
  const ProgramCheck c = check(text, settings);
  return c.ok() ? "no error" : c.error->what();
}

TEST(MachineCodeCheck, AProgramTheMachineCanRunPasses) {
  const std::string ok = "G21 G90\nT2 M6\nG43 H2\nS12000 M3\nG0 X10 Y10\nM8\nG1 X20 F600\nM62 P1\nM0\nM1\nM60\n"
                         "G1 X30\nM63 P1\nM5 M9\nM30\n";
  const ProgramCheck c = check(ok, mill(true));
  EXPECT_TRUE(c.ok()) << c.error->what();
  EXPECT_EQ(c.lines, 15u);
}

TEST(MachineCodeCheck, SpeedBeyondTheSpindlesRange) {
  EXPECT_EQ(error_line("G0 X1\nS30000 M3\n", mill()),
            "mill.ngc:2:1: error: S30000 is above the spindle's maximum of 24000 rpm ([spindle].max_rpm)");
  EXPECT_EQ(error_line("M3 S100\n", mill()),
            "mill.ngc:1:4: error: S100 is below the spindle's minimum of 500 rpm ([spindle].min_rpm)");
  EXPECT_TRUE(check("S24000 M3\nS0\nM5\n", mill()).ok());  // the maximum itself, and S0
}

// LinuxCNC's M61 Q: the tool in the spindle without a change (run from a line puts it on its modal line).
TEST(MachineCodeCheck, M61SaysWhichToolIsInTheSpindle) {
  EXPECT_TRUE(check("M61 Q2\nG43\nG0 X1\nM61 Q0\n", mill()).ok());
  EXPECT_EQ(error_line("G0 X1\n M61 Q7\n", mill()), "mill.ngc:2:2: error: M61: tool 7 is not in the machine's tool table");
  EXPECT_EQ(error_line("M61\n", mill()), "mill.ngc:1:1: error: M61 needs Q, the number of the tool in the spindle");
}

TEST(MachineCodeCheck, ToolChangeToAToolNotInTheTable) {
  EXPECT_EQ(error_line("T1 M6\nG0 X1\nT7\nM6\n", mill()),
            "mill.ngc:4:1: error: M6: tool 7 is not in the machine's tool table");
  EXPECT_TRUE(check("M6 T0\nT7\nT1 M6\n", mill()).ok());  // tool 0 is no tool; selecting 7 alone changes nothing
}

// The table is the machine file's [[tools]] (InterpreterSettings::tools) as the program has it: a
// tool the program enters with G10 L1 before its M6 is in it, as on LinuxCNC; one it enters after is not.
TEST(MachineCodeCheck, ToolTableIsTheInterpretersOwn) {
  EXPECT_TRUE(check("G10 L1 P7 Z40 R2\nT7 M6\nG43\n", mill()).ok());
  EXPECT_EQ(error_line("T7 M6\nG10 L1 P7 Z40\n", mill()),
            "mill.ngc:1:4: error: M6: tool 7 is not in the machine's tool table");
  // The machine file's tools keep their numbers and lengths: T2 is there, T3 is not.
  EXPECT_TRUE(check("T2 M6\n", mill()).ok());
  EXPECT_EQ(error_line("T3 M6\n", mill()), "mill.ngc:1:4: error: M6: tool 3 is not in the machine's tool table");
}

TEST(MachineCodeCheck, SpindleCodesOnAMachineWithoutASpindle) {
  EXPECT_EQ(error_line("G0 X1\n  M3\n", no_spindle()),
            "mill.ngc:2:3: error: M3: this machine has no spindle (no [spindle] in its machine file)");
  EXPECT_EQ(error_line("G0 X1 S1000\n", no_spindle()),
            "mill.ngc:1:7: error: S1000: this machine has no spindle (no [spindle] in its machine file)");
  EXPECT_TRUE(check("S0\nM5\nG0 X1\n", no_spindle()).ok());  // stopping what is not there is harmless
}

TEST(MachineCodeCheck, ConstantSurfaceSpeedIsRefused) {
  EXPECT_EQ(error_line("G21\nG96 M3 S200\n", mill()),
            "mill.ngc:2:1: error: G96 (constant surface speed) is not supported: it sets the speed from a lathe's X "
            "radius, which a milling spindle has not; program the speed in rpm (G97 S...)");
}

TEST(MachineCodeCheck, M3WithoutASpeed) {
  EXPECT_EQ(error_line("G0 X1\nM4\n", mill()),
            "mill.ngc:2:1: error: M4 needs a spindle speed: program S (rpm) before or on this line");
}

TEST(MachineCodeCheck, FeedMovesNeedTheSpindleWhereTheMachineSaysSo) {
  const std::string text = "G0 X1\nG1 X2 F100\n";
  EXPECT_EQ(error_line(text, mill(true)),
            "mill.ngc:2:1: error: a feed move with the spindle off: this machine cuts only with the spindle turning "
            "([spindle].required_for_feed); program M3 or M4 with S before it");
  EXPECT_TRUE(check(text, mill(false)).ok());
  EXPECT_TRUE(check("S1000 M3\nG0 X1\nG1 X2 F100\n", mill(true)).ok());
  // M6 stops the spindle (as LinuxCNC's tool change does): the cut after it needs M3 again.
  EXPECT_TRUE(error_line("S1000 M3\nG1 X2 F100\nT1 M6\nG2 X4 R1\n", mill(true))
                  .starts_with("mill.ngc:4:1: error: a feed move with the spindle off"));
}

TEST(MachineCodeCheck, CoolantAndOutputsNeedTheirOutputs) {
  EXPECT_EQ(error_line("M8\nM7\n", mill()),
            "mill.ngc:2:1: error: M7 (mist coolant): this machine has no output for it ([io].mist)");
  EXPECT_EQ(error_line("M64 P2\n", mill()),
            "mill.ngc:1:5: error: P2: this machine has digital outputs P0 to P1 ([io].outputs)");
}

TEST(MachineCodeCheck, TheInterpreterAloneChecksNoMachineCodes) {
  EXPECT_TRUE(check("G96 M3 S200\nS99999\nM6 T42\nM7\n", InterpreterSettings{}).ok());
}

}  // namespace
}  // namespace nurbsd::interp
