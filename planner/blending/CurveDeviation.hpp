#pragma once
// How far apart two pieces of path are: the Hausdorff distance (the larger of the farthest any point of
// one lies from the other, both ways), measured by dense sampling and local refinement. The corner
// blend's tolerance is checked with it, so both the tool's path and the programmed corner stay within P.
// Planning-side work (allocates), not for the real-time path.

#include <span>
#include <vector>

#include "planner/geometry/Curve.hpp"

namespace nurbsd::planner {

// curve restricted to [u0, u1]; the curve must outlive the piece.
struct CurvePiece {
  const Curve* curve = nullptr;
  double u0 = 0.0;
  double u1 = 0.0;
};

// Distance from points to one piece: the nearest of `samples` + 1 samples, then Newton on
// (C(u) - p) . C'(u) = 0 between that sample's neighbours.
class PieceDistance {
 public:
  PieceDistance(const CurvePiece& piece, int samples);
  double operator()(const Eigen::Vector3d& p) const;

 private:
  CurvePiece piece_;
  std::vector<double> u_;
  std::vector<Eigen::Vector3d> points_;
};

// samples per piece, >= 2.
double hausdorff_distance(std::span<const CurvePiece> a, std::span<const CurvePiece> b, int samples);

}  // namespace nurbsd::planner
