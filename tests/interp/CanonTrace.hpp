#pragma once
// Motion as LinuxCNC's canonical machining calls describe it, and nurbsd's motion blocks in the
// same terms, so that one can be compared with the other step by step. Both sides become machine
// coordinates in mm: the canonical calls are in program units and program coordinates, with the
// offsets, the XY rotation and the tool offset given by their own SET_G5X_OFFSET, SET_G92_OFFSET,
// SET_XY_ROTATION and USE_TOOL_LENGTH_OFFSET calls, applied the way LinuxCNC's canonical layer
// applies them: machine = Rz(rotation) (program + G92) + G5x + tool.

#include <Eigen/Core>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "interp/MotionBlock.hpp"

namespace nurbsd::interp::test {

// rs274 without an INI file works in inches: its tool tables and numbered parameters are in them.
constexpr double rs274_machine_unit_mm = 25.4;

struct CanonStep {
  enum class Kind { traverse, feed, arc, dwell, message };
  Kind kind = Kind::traverse;
  Eigen::Vector3d end = Eigen::Vector3d::Zero();     // machine, mm
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // arc: machine, mm
  int normal_axis = 2;                               // arc: 0 X (G19), 1 Y (G18), 2 Z (G17)
  int turn = 0;                                      // arc: +n counter-clockwise, -n clockwise, n turns
  double feed_mm_min = 0;                            // feed, arc
  double seconds = 0;                                // dwell
  std::string text;                                  // message
  double unit_mm = 1;                                // the program's unit there (tolerances are in it)
  double rounding_mm = 0;                            // how far rs274's printing may put it off
  int origin_line = 0;                               // where it was found (expected file or program)
};

std::string describe(const CanonStep& s);

// The steps of rs274's output (an `expected` file, or rs274 run here); other lines are skipped.
std::vector<CanonStep> parse_canon(std::istream& in);

// The steps of nurbsd's blocks.
std::optional<CanonStep> canon_step(const MotionBlock& block);

// The first difference, or nothing: end points and centres to `tolerance` program units, plus
// the 4-decimal rounding of the printed values and offsets (each in the unit it was printed in).
std::optional<std::string> compare_steps(const std::vector<CanonStep>& expected, const std::vector<CanonStep>& actual,
                                         double tolerance = 1e-4);

}  // namespace nurbsd::interp::test
