#include "planner/geometry/Nurbs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace nurbsd::planner {
namespace {

[[noreturn]] void reject(const std::string& why) { throw std::invalid_argument("NURBS: " + why); }

constexpr int max_order = Nurbs::max_degree + 1;
constexpr int max_derivative = 3;

// B-spline basis functions N_{span-p+j,p}(u) and their derivatives up to order n (rows), in the
// triangular-table form of Piegl & Tiller (The NURBS Book, A2.3), on fixed-size arrays.
using BasisTable = std::array<std::array<double, max_order>, max_derivative + 1>;

void basis_derivatives(const std::vector<double>& U, int span, double u, int p, int n, BasisTable& ders) {
  std::array<std::array<double, max_order>, max_order> ndu{};
  std::array<double, max_order> left{};
  std::array<double, max_order> right{};
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - U[span + 1 - j];
    right[j] = U[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];  // knot differences (lower triangle)
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;  // basis functions (upper triangle)
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
  for (int k = 1; k <= n; ++k) ders[k].fill(0.0);
  if (n == 0) return;

  std::array<std::array<double, max_order>, 2> a{};
  for (int r = 0; r <= p; ++r) {
    int s1 = 0;
    int s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= n && k <= p; ++k) {
      double d = 0.0;
      const int rk = r - k;
      const int pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= n && k <= p; ++k) {
    for (int j = 0; j <= p; ++j) ders[k][j] *= factor;
    factor *= p - k;
  }
}

}  // namespace

Nurbs::Nurbs(int degree, std::vector<Eigen::Vector3d> points, std::vector<double> weights, std::vector<double> knots)
    : degree_(degree), points_(std::move(points)), weights_(std::move(weights)), knots_(std::move(knots)) {
  if (degree_ < 1 || degree_ > max_degree) reject(fmt::format("degree {} is outside 1..{}", degree_, max_degree));
  const std::size_t order = degree_ + 1;
  const std::size_t n = points_.size();
  if (n < order)
    reject(fmt::format("{} control points, a degree-{} curve needs at least {} (its order)", n, degree_, order));
  if (weights_.empty()) weights_.assign(n, 1.0);
  if (weights_.size() != n) reject(fmt::format("{} weights for {} control points", weights_.size(), n));
  if (knots_.size() != n + order)
    reject(fmt::format("{} knots, expected {} ({} control points + order {})", knots_.size(), n + order, n, order));
  for (std::size_t i = 0; i < n; ++i) {
    if (!points_[i].allFinite()) reject(fmt::format("control point {} is not finite", i));
    if (!std::isfinite(weights_[i])) reject(fmt::format("weight {} is not finite", i));
    if (!(weights_[i] > 0.0)) reject(fmt::format("weight {} is {}, weights must be > 0", i, weights_[i]));
  }
  for (std::size_t i = 0; i < knots_.size(); ++i) {
    if (!std::isfinite(knots_[i])) reject(fmt::format("knot {} is not finite", i));
    if (i > 0 && knots_[i] < knots_[i - 1])
      reject(fmt::format("knots must be non-decreasing, knot {} ({}) < knot {} ({})", i, knots_[i], i - 1, knots_[i - 1]));
  }
  for (std::size_t i = 1; i < order; ++i) {
    if (knots_[i] != knots_[0] || knots_[knots_.size() - 1 - i] != knots_.back())
      reject(fmt::format("knot vector is not clamped: the first and the last {} knots must be equal", order));
  }
  if (!(u_end() > u_begin())) reject("the knot vector spans an empty parameter range");
  for (std::size_t i = order; i < n; ++i) {
    if (!(knots_[i] > u_begin() && knots_[i] < u_end()))
      reject(fmt::format("interior knot {} ({}) must lie strictly between the end knots {} and {}", i, knots_[i],
                         u_begin(), u_end()));
  }
  for (std::size_t i = order; i < n;) {  // interior knots
    std::size_t j = i;
    while (j < n && knots_[j] == knots_[i]) ++j;
    if (j - i > static_cast<std::size_t>(degree_))
      reject(fmt::format("interior knot {} has multiplicity {}, at most the degree {} is allowed", knots_[i], j - i, degree_));
    i = j;
  }
  homogeneous_.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    homogeneous_.emplace_back(weights_[i] * points_[i].x(), weights_[i] * points_[i].y(), weights_[i] * points_[i].z(),
                              weights_[i]);
}

int Nurbs::span_of(double u) const {
  const int n = static_cast<int>(points_.size()) - 1;
  const auto first = knots_.begin() + degree_;
  const auto last = knots_.begin() + n + 1;
  return static_cast<int>(std::upper_bound(first, last, u) - knots_.begin()) - 1;
}

CurveDerivatives Nurbs::derivatives(double u, int order) const {
  u = std::clamp(u, u_begin(), u_end());
  order = std::clamp(order, 0, max_derivative);
  const int span = span_of(u);
  BasisTable basis;
  basis_derivatives(knots_, span, u, degree_, order, basis);

  std::array<Eigen::Vector4d, max_derivative + 1> aw;  // derivatives of the homogeneous curve
  for (auto& a : aw) a.setZero();
  for (int k = 0; k <= order; ++k) {
    for (int j = 0; j <= degree_; ++j) aw[k] += basis[k][j] * homogeneous_[span - degree_ + j];
  }
  // Quotient rule: A = w C, so C^(k) = (A^(k) - sum_{i=1..k} binom(k,i) w^(i) C^(k-i)) / w.
  const double w0 = aw[0].w();
  const double w1 = aw[1].w();
  const double w2 = aw[2].w();
  const double w3 = aw[3].w();
  CurveDerivatives d;
  d.point = aw[0].head<3>() / w0;
  if (order >= 1) d.d1 = (aw[1].head<3>() - w1 * d.point) / w0;
  if (order >= 2) d.d2 = (aw[2].head<3>() - 2.0 * w1 * d.d1 - w2 * d.point) / w0;
  if (order >= 3) d.d3 = (aw[3].head<3>() - 3.0 * w1 * d.d2 - 3.0 * w2 * d.d1 - w3 * d.point) / w0;
  return d;
}

std::vector<double> Nurbs::breakpoints() const {
  std::vector<double> out;
  for (std::size_t i = degree_; i + degree_ < knots_.size(); ++i)
    if (out.empty() || knots_[i] != out.back()) out.push_back(knots_[i]);
  return out;
}

}  // namespace nurbsd::planner
