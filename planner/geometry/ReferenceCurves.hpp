#pragma once
// Curves the tests, benchmarks and the demo share: the paper's circle and two cubics.

#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::planner {

// Yang & Red, Table III: the quadratic rational circle of radius 200 mm about the origin in XY.
Nurbs yang_red_circle();
// A non-rational cubic in 3-D with five uneven spans.
Nurbs sample_cubic();
// The same control polygon as a rational cubic with weights from 0.2 to 5.
Nurbs sample_rational_cubic();

}  // namespace nurbsd::planner
