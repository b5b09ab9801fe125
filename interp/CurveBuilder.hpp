#pragma once
// Motion blocks -> planner curves in machine coordinates (program position + work offset + tool
// length): G0/G1 -> Line, G2/G3 -> CircularArc, G06.2/G5.2 -> Nurbs, each with its arc-length
// table. A curve the planner refuses (a degenerate NURBS, a table that does not converge) becomes
// a ProgramError at the block's source, so no half-planned program ever moves.

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "interp/MotionBlock.hpp"
#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/geometry/Curve.hpp"

namespace nurbsd::interp {

struct BuiltCurve {
  std::unique_ptr<const planner::Curve> curve;
  std::unique_ptr<const planner::ArcLengthTable> table;
};

class CurveBuilder {
 public:
  static constexpr double min_length_mm = 1e-9;  // shorter moves are no motion

  // start_machine: where the machine stands before the first block (machine coordinates).
  explicit CurveBuilder(const Eigen::Vector3d& start_machine) : position_(start_machine) {}

  // The curve of a move; empty for a move shorter than min_length_mm and for blocks that are no
  // move (dwell, events). Throws ProgramError.
  std::optional<BuiltCurve> build(const MotionBlock& block);

  const Eigen::Vector3d& position() const { return position_; }  // machine coordinates, mm

 private:
  std::unique_ptr<const planner::Curve> make_curve(const MotionBlock& block, const Eigen::Vector3d& offset) const;

  Eigen::Vector3d position_;
};

// Machine minus program coordinates for a block: its work offset plus its tool length.
inline Eigen::Vector3d machine_offset(const MotionModal& modal) { return modal.work_offset_mm + modal.tool_offset_mm; }

}  // namespace nurbsd::interp
