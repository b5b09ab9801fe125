#pragma once
// A move with corners inside its curve (inner_corners: a NURBS knot where the curve is only C0, a repeated
// control point of a G5.2) as the moves between them, so that the planner joins them as it joins two blocks
// of the same modes: at the junction speed of what each axis and joint can take in one cycle (or a stop
// below one cycle of path acceleration), with a G64 P blend where the move allows one, a stop under G61.
// The lookahead bounds the speed at a point only where two segments meet; inside a segment it bounds it
// over whole table intervals, which at a corner would be the speed of the corner over the intervals
// around it. Each piece is a TrimmedCurve of the move's curve (its parameter, so a fitted run's source
// lines still hold) with its own arc-length table, and reads the move's orientation at the move's own
// path fraction (TrimmedOrientation).

#include <vector>

#include "planner/trajectory/PathSource.hpp"

namespace nurbsd::planner {

// The pieces of item in path order; item itself (one piece) when it has no inner corner, is a joint move
// or a turn on the spot, or is a stop. A corner that would leave a piece shorter than
// CornerSplice::min_piece_mm is not cut.
std::vector<PathItem> split_at_inner_corners(PathItem item);

}  // namespace nurbsd::planner
