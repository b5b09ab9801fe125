#pragma once
// The machine codes of a program against what the machine offers, block by block in program
// order: the first code the machine cannot do is a ProgramError at its word, so a program that
// would fail at its tool change or spindle start is refused at load, before anything moves.

#include <map>

#include "interp/MachineCodeSettings.hpp"
#include "interp/MotionBlock.hpp"

namespace nurbsd::interp {

class MachineCodeCheck {
 public:
  // Keeps references to both. tools: tool number -> length (the machine file's tool table).
  MachineCodeCheck(const MachineCodeSettings& machine, const std::map<int, double>& tools)
      : machine_(&machine), tools_(&tools) {}

  // Throws ProgramError at the block's word.
  void check(const MotionBlock& block);

  double spindle_rpm() const { return rpm_; }  // the last S
  bool spindle_on() const { return on_; }       // M3 or M4 in force

 private:
  void check_event(const MachineEvent& event, const SourceLocation& at);

  const MachineCodeSettings* machine_;
  const std::map<int, double>* tools_;
  double rpm_ = 0.0;
  bool on_ = false;
};

}  // namespace nurbsd::interp
