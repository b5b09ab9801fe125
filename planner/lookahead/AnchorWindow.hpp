#pragma once
// One planning window of the lookahead (see LookaheadPlanner.hpp for the method): the boundaries
// of the sections from the origin to the horizon with their speed caps, the anchors where the plan
// touches a limit at zero acceleration, the backward and forward passes over them, the piece for
// each pair of anchors, and the refinement that anchors the limit a piece breaks worst.
// A workspace: kept by the planner so that a re-plan does not reallocate.

#include <cstddef>
#include <vector>

#include "planner/limits/PathSpeedLimit.hpp"
#include "planner/lookahead/SCurveProfile.hpp"

namespace nurbsd::planner {

class AnchorWindow {
 public:
  // Boundaries 0..n: 0 the origin (at speed v0), i the end of local section i = path section
  // k0 + i - 1, up to the section that holds `horizon`, where the plan stops.
  void set_boundaries(const PathSpeedLimit& path, std::size_t k0, double s0, double v0, double horizon,
                      double override);
  // n: the number of sections in the window.
  std::size_t section_count() const { return pos_.size() - 1; }
  // The cap of the first section: the origin's speed must not exceed it.
  double first_cap() const { return cap_[1]; }
  // The anchors: the two ends, and the boundaries at the path lengths `warm` of an earlier plan.
  void seed_anchors(const std::vector<double>* warm);

  // From the stop at the horizon back to the origin; returns the fastest the origin may be.
  double backward_pass(double a_max, double j_max);
  // From the origin at v0 forward, within what the backward pass allows.
  void forward_pass(double v0, double a_max, double j_max);

  std::size_t piece_count() const { return anchors_.size() - 1; }
  double piece_start(std::size_t q) const { return pos_[anchors_[q]]; }
  // At rest where piece q starts, up to the rounding that a stop can be left with: a piece that must
  // end at 0 but only fits its length a hair above it (9e-15 mm/s at a corner at 40 Hz) ends there.
  bool starts_at_rest(std::size_t q) const {
    constexpr double rounding_mm_s = 1e-10;
    return fwd_[q] <= rounding_mm_s;
  }
  struct Piece {
    SCurveProfile profile;
    double lowest_cap = 0.0;  // the lowest limit it spans: only a peak above it can break one
  };
  // The piece from anchor q to anchor q + 1 at the speeds the passes gave (throws std::logic_error
  // when the passes allowed a piece that cannot be made).
  Piece piece(std::size_t q, double a_max, double j_max);

  void begin_refinement() { added_.clear(); }
  // Anchors the limit piece q breaks worst, if it breaks any.
  void anchor_worst_limit(std::size_t q, const Piece& piece);
  // Takes the anchors found since begin_refinement(); false if there were none (the plan fits).
  bool refine();
  // Path lengths of the anchors between the two ends.
  void inner_anchors(std::vector<double>& out) const;

 private:
  struct BrokenLimit {
    std::size_t boundary = 0;  // 0: none broken
    bool section = false;      // the cap of the section ending at `boundary`, else the boundary's cap
  };
  BrokenLimit worst_limit(std::size_t q, const SCurveProfile& piece) const;

  std::vector<double> pos_, cap_, boundary_cap_, back_, fwd_;
  std::vector<std::size_t> anchors_, added_, checked_end_;
  std::vector<double> checked_v0_, checked_v1_;
};

}  // namespace nurbsd::planner
