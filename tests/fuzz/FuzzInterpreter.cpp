// libFuzzer: arbitrary bytes as a program. Any outcome but a clean run or a ProgramError (a
// crash, a sanitizer report, a hang, a leak, another exception) is a bug.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "interp/GcodeInterpreter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace nurbsd;
  using namespace nurbsd::interp;
  InterpreterSettings settings;
  settings.work_offsets[55] = Eigen::Vector3d(10, 20, 30);
  settings.tools.set(1, interp::Tool{Eigen::Vector3d(0, 0, 50), 6.0});
  // A loop that never ends stops at the iteration limit: keep it small so one input stays fast.
  settings.limits.max_iterations = 10000;
  // The first byte picks the P-is-degree switch and block delete, so both paths are reached.
  if (size > 0) {
    settings.nurbs_p_is_degree = (data[0] & 1) != 0;
    settings.block_delete = (data[0] & 2) != 0;
  }
  std::istringstream program(std::string(reinterpret_cast<const char*>(data), size));
  GcodeInterpreter interpreter(program, "fuzz.ngc", settings);
  try {
    while (interpreter.next_block()) {
    }
  } catch (const ProgramError&) {
  }
  return 0;
}
