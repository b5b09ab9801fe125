#include "planner/lookahead/AnchorWindow.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "planner/lookahead/PieceSpeeds.hpp"

namespace nurbsd::planner {

using lookahead_detail::exceeds;
using lookahead_detail::peak_range;
using lookahead_detail::speed_tol;

namespace {

// Highest speed at one end of a stretch of length d whose other end is at lo, both at zero
// acceleration; shaved so that the ramp recomputed from the two speeds still fits in d.
double reach(double lo, double d, double a, double j) {
  const double hi = SCurveProfile::max_ramp_speed(lo, d, a, j);
  return lo + (hi - lo) * (1.0 - 1e-7);
}

}  // namespace

void AnchorWindow::set_boundaries(const PathSpeedLimit& path, std::size_t k0, double s0, double v0,
                                  double horizon, double override) {
  const std::size_t k_last = std::min(path.section_at(horizon), path.size() - 1);
  const std::size_t n = k_last + 1 - k0;
  pos_.assign(n + 1, 0.0);
  cap_.assign(n + 2, std::numeric_limits<double>::infinity());
  boundary_cap_.assign(n + 1, 0.0);
  pos_[0] = s0;
  for (std::size_t i = 1; i <= n; ++i) {
    pos_[i] = path[k0 + i - 1].s_end;
    cap_[i] = PathSpeedLimit::cap(path[k0 + i - 1], override);
  }
  boundary_cap_[0] = v0;
  for (std::size_t i = 1; i < n; ++i)
    boundary_cap_[i] = std::min({cap_[i], cap_[i + 1], path[k0 + i - 1].junction});
  boundary_cap_[n] = 0.0;  // stop at the horizon
}

void AnchorWindow::seed_anchors(const std::vector<double>* warm) {
  const std::size_t n = pos_.size() - 1;
  anchors_.assign(1, 0);
  if (warm)
    for (double s_anchor : *warm)
      if (auto it = std::lower_bound(pos_.begin() + 1, pos_.end() - 1, s_anchor); it != pos_.end() - 1 && *it == s_anchor)
        anchors_.push_back(static_cast<std::size_t>(it - pos_.begin()));
  anchors_.push_back(n);
  checked_end_.assign(n + 1, n + 1);
  checked_v0_.resize(n + 1);
  checked_v1_.resize(n + 1);
}

double AnchorWindow::backward_pass(double a_max, double j_max) {
  const std::size_t m = anchors_.size();
  back_.assign(m, 0.0);
  for (std::size_t q = m - 1; q-- > 0;) {
    const double d = pos_[anchors_[q + 1]] - pos_[anchors_[q]];
    // Unshaved at the origin: its speed is given, and a re-plan often starts exactly where
    // the last plan's ramp into the next anchor begins.
    back_[q] = q == 0 ? SCurveProfile::max_ramp_speed(back_[1], d, a_max, j_max)
                      : std::min(boundary_cap_[anchors_[q]], reach(back_[q + 1], d, a_max, j_max));
  }
  return back_[0];
}

void AnchorWindow::forward_pass(double v0, double a_max, double j_max) {
  const std::size_t m = anchors_.size();
  fwd_.assign(m, v0);
  for (std::size_t q = 1; q < m; ++q) {
    const double d = pos_[anchors_[q]] - pos_[anchors_[q - 1]];
    fwd_[q] = std::min(back_[q], reach(fwd_[q - 1], d, a_max, j_max));
  }
}

AnchorWindow::Piece AnchorWindow::piece(std::size_t q, double a_max, double j_max) {
  const std::size_t ia = anchors_[q], ib = anchors_[q + 1];
  double v_top = std::max(fwd_[q], fwd_[q + 1]), lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = ia + 1; i <= ib; ++i) {
    v_top = std::max(v_top, cap_[i]);
    lowest = std::min(lowest, cap_[i]);
    if (i < ib) lowest = std::min(lowest, boundary_cap_[i]);
  }
  const double length = pos_[ib] - pos_[ia];
  Piece out;
  out.lowest_cap = lowest;
  ProfileResult r = SCurveProfile::calculate({length, fwd_[q], fwd_[q + 1], {v_top, a_max, j_max}}, out.profile);
  if (r.status == ProfileStatus::end_speed_unreachable && std::abs(r.reachable_end_speed - fwd_[q + 1]) <= speed_tol * v_top) {
    // Rounding at the edge of what the passes allowed: end at the speed that fits.
    fwd_[q + 1] = r.reachable_end_speed;
    r = SCurveProfile::calculate({length, fwd_[q], fwd_[q + 1], {v_top, a_max, j_max}}, out.profile);
  }
  if (!r.ok()) throw std::logic_error("lookahead: no profile for a piece the passes allowed: " + r.message);
  if (std::abs(out.profile.length() - length) > 1e-9 * length + 1e-12)
    throw std::logic_error(fmt::format("lookahead: piece length {} for a span of {} (v0={} v1={} top={})",
                                       out.profile.length(), length, fwd_[q], fwd_[q + 1], v_top));
  return out;
}

AnchorWindow::BrokenLimit AnchorWindow::worst_limit(std::size_t q, const SCurveProfile& piece) const {
  // At a boundary, or inside a section at its peak.
  const std::size_t ia = anchors_[q], ib = anchors_[q + 1];
  const auto [peak_a, peak_b] = peak_range(piece);
  double worst = 1.0 + speed_tol;
  BrokenLimit broken;
  double v_prev = fwd_[q];
  for (std::size_t i = ia + 1; i <= ib; ++i) {
    // Only limits below the peak can be broken; the speed is needed only next to them.
    const bool needed = cap_[i] < piece.peak_speed() || (i < ib && boundary_cap_[i] < piece.peak_speed()) ||
                        (i < ib && cap_[i + 1] < piece.peak_speed());
    if (!needed) {
      v_prev = -1.0;  // unknown, and not needed by the next section either
      continue;
    }
    const double v_here = i == ib ? fwd_[q + 1] : piece.speed_at_length(pos_[i] - pos_[ia]);
    if (i < ib && exceeds(v_here, boundary_cap_[i])) {
      const double ratio = v_here / std::max(boundary_cap_[i], 1e-12);
      if (ratio > worst) worst = ratio, broken = {i, false};
    }
    const double a = pos_[i - 1] - pos_[ia], b = pos_[i] - pos_[ia];
    if (v_prev < 0.0) v_prev = piece.speed_at_length(a);
    const double v_in = peak_a <= b && peak_b >= a ? piece.peak_speed() : std::max(v_prev, v_here);
    if (exceeds(v_in, cap_[i]) && v_in / cap_[i] > worst) worst = v_in / cap_[i], broken = {i, true};
    v_prev = v_here;
  }
  return broken;
}

void AnchorWindow::anchor_worst_limit(std::size_t q, const Piece& piece) {
  if (!exceeds(piece.profile.peak_speed(), piece.lowest_cap)) return;
  const std::size_t ia = anchors_[q], ib = anchors_[q + 1];
  // Checked in an earlier round with the same ends and speeds.
  if (checked_end_[ia] == ib && checked_v0_[ia] == fwd_[q] && checked_v1_[ia] == fwd_[q + 1]) return;
  const BrokenLimit broken = worst_limit(q, piece.profile);
  const std::size_t w = broken.boundary;
  if (w == 0) {
    checked_end_[ia] = ib, checked_v0_[ia] = fwd_[q], checked_v1_[ia] = fwd_[q + 1];
    return;
  }
  if (broken.section) {
    // Cruise through that section: anchor both its ends.
    if (w - 1 > ia) added_.push_back(w - 1);
    if (w < ib) added_.push_back(w);
  } else {
    // Touch the broken limit, and the whole run of equal limits it belongs to.
    std::size_t lo = w, hi = w;
    while (lo - 1 > ia && boundary_cap_[lo - 1] == boundary_cap_[w]) --lo;
    while (hi + 1 < ib && boundary_cap_[hi + 1] == boundary_cap_[w]) ++hi;
    added_.push_back(lo);
    if (hi != lo) added_.push_back(hi);
  }
}

bool AnchorWindow::refine() {
  if (added_.empty()) return false;
  anchors_.insert(anchors_.end(), added_.begin(), added_.end());
  std::sort(anchors_.begin(), anchors_.end());
  anchors_.erase(std::unique(anchors_.begin(), anchors_.end()), anchors_.end());
  return true;
}

void AnchorWindow::inner_anchors(std::vector<double>& out) const {
  out.clear();
  for (std::size_t q = 1; q + 1 < anchors_.size(); ++q) out.push_back(pos_[anchors_[q]]);
}

}  // namespace nurbsd::planner
