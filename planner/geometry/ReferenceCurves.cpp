#include "planner/geometry/ReferenceCurves.hpp"

namespace nurbsd::planner {
namespace {

std::vector<Eigen::Vector3d> cubic_polygon() {
  return {{0, 0, 0},    {40, 60, 5},   {100, 80, 10},  {160, 20, 0},
          {220, -40, -10}, {260, 30, 20}, {300, 100, 15}, {340, 60, 0}};
}

std::vector<double> cubic_knots() { return {0, 0, 0, 0, 0.15, 0.3, 0.55, 0.7, 1, 1, 1, 1}; }

}  // namespace

Nurbs yang_red_circle() {
  return Nurbs(2, {{200, 0, 0}, {200, 200, 0}, {-200, 200, 0}, {-200, 0, 0}, {-200, -200, 0}, {200, -200, 0}, {200, 0, 0}},
               {1, 0.5, 0.5, 1, 0.5, 0.5, 1}, {0, 0, 0, 0.25, 0.5, 0.5, 0.75, 1, 1, 1});
}

Nurbs sample_cubic() { return Nurbs(3, cubic_polygon(), {}, cubic_knots()); }

Nurbs sample_rational_cubic() { return Nurbs(3, cubic_polygon(), {1, 0.2, 3, 5, 0.5, 2, 0.3, 1}, cubic_knots()); }

}  // namespace nurbsd::planner
