#include "planner/blending/SplineFit.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "planner/geometry/BSplineBasis.hpp"
#include "planner/blending/PolylineDeviation.hpp"

namespace nurbsd::planner {

namespace {

constexpr int degree = 3;
constexpr std::size_t min_points_per_span = 4;

int span_of(const std::vector<double>& knots, int control_points, double u) {
  return static_cast<int>(std::upper_bound(knots.begin() + degree, knots.begin() + control_points, u) - knots.begin()) - 1;
}

// Least squares over the free control points; P0 = Q0, P_last = Q_n and, with a start tangent,
// P1 on it where a chord-length parametrised curve of this length would put it.
std::optional<Nurbs> least_squares(std::span<const Eigen::Vector3d> q, const std::vector<double>& u,
                                   const std::vector<double>& knots, const SplineFitOptions& options, double length) {
  const int count = static_cast<int>(knots.size()) - degree - 1;
  std::vector<Eigen::Vector3d> control(count, Eigen::Vector3d::Zero());
  std::vector<bool> fixed(count, false);
  control.front() = q.front(), fixed.front() = true;
  control.back() = q.back(), fixed.back() = true;
  if (options.start_tangent) {
    control[1] = q.front() + *options.start_tangent * (length * knots[degree + 1] / degree);
    fixed[1] = true;
  }
  std::vector<int> unknown(count, -1);
  int unknowns = 0;
  for (int i = 0; i < count; ++i)
    if (!fixed[i]) unknown[i] = unknowns++;
  if (unknowns == 0) return std::nullopt;

  std::vector<Eigen::Triplet<double>> normal;
  normal.reserve(q.size() * 16);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns, 3);
  for (std::size_t k = 1; k + 1 < q.size(); ++k) {
    const int span = span_of(knots, count, u[k]);
    std::array<double, degree + 1> n;
    bspline_basis(knots, span, u[k], degree, n);
    Eigen::Vector3d r = q[k];
    for (int j = 0; j <= degree; ++j)
      if (fixed[span - degree + j]) r -= n[j] * control[span - degree + j];
    for (int a = 0; a <= degree; ++a) {
      const int row = unknown[span - degree + a];
      if (row < 0) continue;
      rhs.row(row) += n[a] * r.transpose();
      for (int b = 0; b <= degree; ++b)
        if (const int col = unknown[span - degree + b]; col >= 0) normal.emplace_back(row, col, n[a] * n[b]);
    }
  }
  Eigen::SparseMatrix<double> m(unknowns, unknowns);
  m.setFromTriplets(normal.begin(), normal.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(m);
  if (solver.info() != Eigen::Success) return std::nullopt;
  const Eigen::MatrixXd p = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !p.allFinite()) return std::nullopt;
  for (int i = 0; i < count; ++i)
    if (unknown[i] >= 0) control[i] = p.row(unknown[i]).transpose();
  return Nurbs(degree, std::move(control), {}, knots);
}

// Clamped cubic knots with the given interior knots.
std::vector<double> clamped(const std::vector<double>& interior) {
  std::vector<double> knots(degree + 1, 0.0);
  knots.insert(knots.end(), interior.begin(), interior.end());
  knots.insert(knots.end(), degree + 1, 1.0);
  return knots;
}

}  // namespace

std::optional<SplineFit> fit_spline(std::span<const Eigen::Vector3d> points, const SplineFitOptions& options) {
  if (points.size() < 3) throw std::invalid_argument("spline fit: needs at least 3 points");
  const std::size_t n = points.size();
  std::vector<double> u(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) {
    const double chord = (points[k] - points[k - 1]).norm();
    if (!(chord > 0.0)) throw std::invalid_argument("spline fit: two consecutive points are equal");
    u[k] = u[k - 1] + chord;
  }
  const double length = u.back();
  for (double& v : u) v /= length;
  u.back() = 1.0;

  const std::size_t most_spans = std::max<std::size_t>(1, (n - 1) / min_points_per_span);
  const std::size_t spans = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::ceil(length / options.initial_span_mm)), 1, most_spans);
  std::vector<double> interior;
  for (std::size_t i = 1; i < spans; ++i) interior.push_back(static_cast<double>(i) / spans);

  for (int round = 0; round < options.max_rounds; ++round) {
    const std::vector<double> knots = clamped(interior);
    std::optional<Nurbs> curve = least_squares(points, u, knots, options, length);
    if (!curve) return std::nullopt;
    const PolylineDeviation dev = measure_polyline_deviation(*curve, points, u, options.sample_spacing_mm);
    if (dev.max_mm <= options.tolerance_mm) return SplineFit{std::move(*curve), std::move(u), dev.max_mm};
    // A knot in the middle of every span that is too far off and has points enough to split.
    const std::vector<double> breaks = curve->breakpoints();
    std::vector<double> refined;
    bool split = false;
    for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
      if (s > 0) refined.push_back(breaks[s]);
      if (dev.span_max_mm[s] <= options.tolerance_mm) continue;
      const auto inside = std::upper_bound(u.begin(), u.end(), breaks[s + 1]) - std::lower_bound(u.begin(), u.end(), breaks[s]);
      if (static_cast<std::size_t>(inside) < 2 * min_points_per_span) continue;
      refined.push_back(0.5 * (breaks[s] + breaks[s + 1]));
      split = true;
    }
    const bool moved = dev.foot_parameters != u;
    if (!split && !moved) return std::nullopt;
    interior = std::move(refined);
    u = dev.foot_parameters;
  }
  return std::nullopt;
}

}  // namespace nurbsd::planner
