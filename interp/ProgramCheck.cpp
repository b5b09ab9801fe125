#include "interp/ProgramCheck.hpp"

#include "interp/GcodeInterpreter.hpp"

namespace nurbsd::interp {

ProgramCheck check_program(std::istream& program, const std::string& file_name,
                           const InterpreterSettings& settings) {
  GcodeInterpreter interpreter(program, file_name, settings);
  return check_blocks(interpreter);
}

}  // namespace nurbsd::interp
