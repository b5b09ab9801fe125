#include "interp/ProgramCheck.hpp"

#include "interp/GcodeInterpreter.hpp"
#include "interp/MachineCodeCheck.hpp"

namespace nurbsd::interp {

ProgramCheck check_program(std::istream& program, const std::string& file_name,
                           const InterpreterSettings& settings) {
  GcodeInterpreter interpreter(program, file_name, settings);
  if (!settings.machine_codes) return check_blocks(interpreter);
  MachineCodeCheck codes(*settings.machine_codes, interpreter.tools());
  return check_blocks(interpreter, [&codes](const MotionBlock& block) { codes.check(block); });
}

}  // namespace nurbsd::interp
