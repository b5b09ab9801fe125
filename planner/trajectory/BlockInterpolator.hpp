#pragma once
// One motion block, cycle by cycle: the path length from a velocity profile, u from the
// predictor-corrector, point and unit tangent from the curve. Bounded work and no allocation per cycle.

#include <Eigen/Core>

#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/arclength/ParameterPredictor.hpp"
#include "planner/lookahead/VelocityProfile.hpp"

namespace nurbsd::planner {

struct Setpoint {
  double t = 0.0;  // s since the block's start
  PathState path;  // s, v, a, j along the path
  double u = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero();
  bool last = false;  // the block's end point: s = length, u = u_end
};

class BlockInterpolator {
 public:
  struct Options {
    double cycle_s = 1e-3;
    double start_time_s = 0.0;  // time already spent in this block (the previous block's overshoot)
    ParameterPredictor::Options predictor;
  };

  // Keeps references to table and profile. Throws std::invalid_argument for a cycle <= 0 or a profile
  // whose length differs from the curve's by more than 1e-9 relative.
  BlockInterpolator(const ArcLengthTable& table, const VelocityProfile& profile, const Options& options);
  BlockInterpolator(const ArcLengthTable&& table, const VelocityProfile& profile, const Options& options) = delete;
  BlockInterpolator(const ArcLengthTable& table, const VelocityProfile&& profile, const Options& options) = delete;

  // The next cycle's setpoint; after the last one, the end point again.
  Setpoint next();
  bool done() const { return done_; }
  // Once done: how far the last cycle reached past the block's end, s (start_time_s of the next block).
  double time_past_end() const { return done_ ? t_ - profile_->duration() : 0.0; }
  std::size_t cycles() const { return cycles_; }

 private:
  const ArcLengthTable* table_;
  const VelocityProfile* profile_;
  ParameterPredictor predictor_;
  double cycle_;
  double t_;
  std::size_t cycles_ = 0;
  bool done_ = false;
};

}  // namespace nurbsd::planner
