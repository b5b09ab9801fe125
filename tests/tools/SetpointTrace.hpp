#pragma once
// nurbs-plan's CSV read back and measured the way a machine builder would with a scope: speed,
// acceleration and jerk along the path and per axis from finite differences of the positions,
// and the chord error against the exact geometry sampled densely. Test-only.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace nurbsd::test {

struct Trace {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;  // program coordinates
  std::vector<double> feed;
  std::vector<int> line;
  std::string header;
};

inline Trace read_trace(const std::string& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error("cannot read " + csv);
  Trace tr;
  std::getline(in, tr.header);
  std::string row;
  while (std::getline(in, row)) {
    std::istringstream s(row);
    std::array<double, 6> v{};
    char comma = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      s >> v[i];
      if (i + 1 < v.size()) s >> comma;
    }
    tr.t.push_back(v[0]);
    tr.p.emplace_back(v[1], v[2], v[3]);
    tr.feed.push_back(v[4]);
    tr.line.push_back(static_cast<int>(v[5]));
  }
  return tr;
}

struct Peaks {
  double speed = 0, accel = 0, jerk = 0;      // along the path
  Eigen::Vector3d axis_speed = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_accel = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_jerk = Eigen::Vector3d::Zero();
};

// The exact path as dense samples in order, each with its speed cap for the lower bound.
struct ExactPath {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> cap;
  void add(const Eigen::Vector3d& p, double v) {
    points.push_back(p);
    cap.push_back(v);
  }
  void limit_last(double v) { cap.back() = std::min(cap.back(), v); }
};

struct Projection {
  std::vector<double> s;  // arc length along the exact path of the start and every setpoint
  double chord_error = 0.0;  // largest distance of the exact path from a chord between setpoints
  double off_path = 0.0;     // largest distance of a setpoint from the exact path
};

inline double distance_to_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  double* f_out = nullptr) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double f = l2 > 0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  if (f_out) *f_out = f;
  return (a + f * ab - x).norm();
}

inline Projection project(const Trace& tr, const Eigen::Vector3d& start, const ExactPath& exact, double max_step_mm) {
  const std::vector<Eigen::Vector3d>& path = exact.points;
  std::vector<double> cum(path.size(), 0.0);
  double spacing = 1e300;  // the smallest, so that the search window spans a whole step
  for (std::size_t k = 1; k < path.size(); ++k) {
    cum[k] = cum[k - 1] + (path[k] - path[k - 1]).norm();
    if (cum[k] > cum[k - 1]) spacing = std::min(spacing, cum[k] - cum[k - 1]);
  }
  std::vector<Eigen::Vector3d> p{start};
  p.insert(p.end(), tr.p.begin(), tr.p.end());
  const std::size_t window = static_cast<std::size_t>(std::ceil((max_step_mm + 0.05) / spacing)) + 2;
  Projection out;
  out.s.push_back(0.0);
  std::size_t at = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    // Nearest segment of the exact path ahead of the last one, within one step's reach.
    double best_d = 1e300, best_s = 0.0;
    std::size_t best = at;
    for (std::size_t k = at; k + 1 < std::min(path.size(), at + window); ++k) {
      double f = 0.0;
      const double d = distance_to_segment(p[i], path[k], path[k + 1], &f);
      if (d < best_d - 1e-12) best_d = d, best = k, best_s = cum[k] + f * (cum[k + 1] - cum[k]);
    }
    out.off_path = std::max(out.off_path, best_d);
    for (std::size_t k = at + 1; k <= best; ++k)
      out.chord_error = std::max(out.chord_error, distance_to_segment(path[k], p[i - 1], p[i]));
    out.s.push_back(best_s);
    at = best;
  }
  return out;
}

// Finite differences over the cycle h (the start position at t = 0 before the first row): along
// the path from the arc length s, per axis from the positions.
inline Peaks measure(const Trace& tr, const Eigen::Vector3d& start, const std::vector<double>& s, double h) {
  std::vector<Eigen::Vector3d> p{start};
  p.insert(p.end(), tr.p.begin(), tr.p.end());
  Peaks k;
  const std::size_t n = p.size();
  std::vector<double> v(n - 1), a(n - 2);
  std::vector<Eigen::Vector3d> va(n - 1), aa(n - 2);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    va[i] = (p[i + 1] - p[i]) / h;
    v[i] = (s[i + 1] - s[i]) / h;
    k.speed = std::max(k.speed, std::abs(v[i]));
    k.axis_speed = k.axis_speed.cwiseMax(va[i].cwiseAbs());
  }
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    a[i] = (v[i + 1] - v[i]) / h;
    aa[i] = (va[i + 1] - va[i]) / h;
    k.accel = std::max(k.accel, std::abs(a[i]));
    k.axis_accel = k.axis_accel.cwiseMax(aa[i].cwiseAbs());
  }
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    k.jerk = std::max(k.jerk, std::abs((a[i + 1] - a[i]) / h));
    k.axis_jerk = k.axis_jerk.cwiseMax(((aa[i + 1] - aa[i]) / h).cwiseAbs());
  }
  return k;
}

// Per-axis jerk from third differences over m cycles, (p[i+3m] - 3 p[i+2m] + 3 p[i+m] - p[i]) / (m h)^3.
// Why that is still a valid bound: it equals a weighted mean of the one-cycle third differences it
// spans (weights >= 0 summing to 1: three boxes of m cycles convolved), and for a smooth motion
// the third derivative at some point of the window, so it never reads above the true peak; a limit
// it breaks is broken. What it gives up is a spike narrower than m cycles, which the drives' own
// filtering smooths the same way; what it gains is rounding noise (and the kinks of a polyline's
// vertices seen one cycle at a time) divided by m^3.
inline Eigen::Vector3d axis_jerk_over(const Trace& tr, const Eigen::Vector3d& start, int m, double h) {
  std::vector<Eigen::Vector3d> p{start};
  p.insert(p.end(), tr.p.begin(), tr.p.end());
  const std::size_t w = static_cast<std::size_t>(m);
  const double scale = 1.0 / std::pow(m * h, 3);
  Eigen::Vector3d peak = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i + 3 * w < p.size(); ++i)
    peak = peak.cwiseMax(((p[i + 3 * w] - 3 * p[i + 2 * w] + 3 * p[i + w] - p[i]) * scale).cwiseAbs());
  return peak;
}

// Time-optimal time along the exact path with its speed caps (jerk ignored): forward and
// backward passes with acceleration a, at rest at both ends.
inline double lower_bound_time(const ExactPath& path, double a) {
  std::vector<double> cap = path.cap;
  std::vector<double> ds(cap.size() - 1);
  for (std::size_t i = 0; i + 1 < cap.size(); ++i) ds[i] = (path.points[i + 1] - path.points[i]).norm();
  cap.front() = cap.back() = 0.0;
  for (std::size_t i = 1; i < cap.size(); ++i) cap[i] = std::min(cap[i], std::sqrt(cap[i - 1] * cap[i - 1] + 2 * a * ds[i - 1]));
  for (std::size_t i = cap.size() - 1; i-- > 0;) cap[i] = std::min(cap[i], std::sqrt(cap[i + 1] * cap[i + 1] + 2 * a * ds[i]));
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < cap.size(); ++i)
    if (ds[i] > 0) t += 2.0 * ds[i] / (cap[i] + cap[i + 1]);
  return t;
}

}  // namespace nurbsd::test
