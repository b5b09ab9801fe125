#pragma once
// The machine codes of a program against what the machine offers, block by block in program
// order: the first code the machine cannot do is a ProgramError at its word, so a program that
// would fail at its tool change or spindle start is refused at load, before anything moves.

#include "interp/MachineCodeSettings.hpp"
#include "interp/MotionBlock.hpp"
#include "interp/ToolTable.hpp"

namespace nurbsd::interp {

class MachineCodeCheck {
 public:
  // Keeps references to both. tools: the interpreter's tool table (the machine file's [[tools]] and
  // what the program set with G10 L1 so far), as of the block checked.
  MachineCodeCheck(const MachineCodeSettings& machine, const ToolTable& tools)
      : machine_(&machine), tools_(&tools) {}

  // Throws ProgramError at the block's word.
  void check(const MotionBlock& block);

  double spindle_rpm() const { return rpm_; }  // the last S
  bool spindle_on() const { return on_; }       // M3 or M4 in force

 private:
  void check_event(const MachineEvent& event, const SourceLocation& at);

  const MachineCodeSettings* machine_;
  const ToolTable* tools_;
  double rpm_ = 0.0;
  bool on_ = false;
};

}  // namespace nurbsd::interp
