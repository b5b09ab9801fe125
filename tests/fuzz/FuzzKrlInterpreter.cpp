// libFuzzer: arbitrary bytes as a KRL program, and every motion it yields turned into curves. Any
// outcome but a clean run or a ProgramError (a crash, a sanitizer report, a hang, another exception)
// is a bug.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "interp/krl/KrlInterpreter.hpp"
#include "interp/krl/RobotPath.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace nurbsd::interp;
  std::istringstream program(std::string(reinterpret_cast<const char*>(data), size));
  krl::KrlInterpreter interpreter(program, "fuzz.src");
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  try {
    while (auto block = interpreter.next_block()) {
      for (const krl::RobotSegment& s : krl::robot_segments(*block, tool))
        if (s.curve) tool.translation() = s.curve->point(s.curve->u_end());  // no curve: a turn on the spot
    }
  } catch (const ProgramError&) {
  }
  return 0;
}
