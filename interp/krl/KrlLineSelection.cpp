#include "interp/krl/KrlLineSelection.hpp"

#include <memory>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "interp/ProgramError.hpp"
#include "interp/krl/KrlInterpreter.hpp"

namespace nurbsd::interp::krl {

namespace {

const char* block_name(const RobotPayload& p) {
  if (std::holds_alternative<SplineMove>(p)) return "SPLINE";
  if (std::holds_alternative<NurbsPoseMove>(p)) return "NURBS";
  return "motion";
}

}  // namespace

KrlLineSelection select_krl_line(const std::string& program, const std::string& name, int line) {
  std::vector<std::string> lines;
  {
    std::istringstream in(program);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  KrlLineSelection out;
  if (line < 1 || line > int(lines.size())) {
    out.error = fmt::format("{}: start at line {}: the program has lines 1 to {}", name, line, lines.size());
    return out;
  }
  const std::string& text = lines[std::size_t(line - 1)];
  const std::size_t first = text.find_first_not_of(" \t\r");
  const SourceLocation at{std::make_shared<const std::string>(name), line, first == std::string::npos ? 1 : int(first) + 1};
  const auto refuse = [&](const std::string& why) {
    out.error = ProgramError(at, fmt::format("start at line {}: {}", line, why)).what();
    return out;
  };

  std::istringstream in(program);
  KrlInterpreter interpreter(in, name);
  bool before = false, from = false;
  while (const std::optional<RobotBlock> block = interpreter.next_block()) {
    const int begin = block->source.line, end = interpreter.lines_read();  // a SPLINE ends at its ENDSPLINE
    if (!out.first_motion) out.first_motion = begin;
    out.last_motion = begin;
    if (begin < line && line <= end)
      return refuse(fmt::format("it is inside the {} of lines {} to {}, which runs as one motion: start at line {}",
                                block_name(block->payload), begin, end, begin));
    (begin < line ? before : from) = true;
  }
  if (!before)
    return refuse(out.first_motion ? fmt::format("no motion before it (the first is at line {}): a plain start does the same",
                                                 out.first_motion)
                                   : "the program has no motion");
  if (!from) return refuse(fmt::format("no motion from it on (the last begins at line {})", out.last_motion));
  return out;
}

}  // namespace nurbsd::interp::krl
