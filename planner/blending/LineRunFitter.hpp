#pragma once
// A PathSource stage for dense CAM output: runs of consecutive short straight moves (same feed,
// offset and blend tolerance, no rapid, no exact stop, no stop or other move between, every turn
// small) become one smooth cubic curve (SplineFit) within a tolerance of every programmed point
// and segment, so the path is planned along the shape the points describe and not through a kink
// at every rounded point. Everything else passes unchanged, in order.
//
// Tolerance: options.tolerance_mm (the machine's), or the run's G64 P / C_DIS (blend_tolerance_mm)
// where that is smaller: a curve never strays further than the program lets its corners be cut;
// options.tolerance_mm = 0 leaves the lines as they are. A fitted curve reports the first line of its run, and
// along it (SourceLines) the line of the programmed segment each part was fitted to.
// Runs are bounded in points and length, so memory and latency stay bounded on any program;
// where a run was cut only by those bounds the next curve leaves along the last one's end
// tangent, so the cut is no corner. A run that does not fit within the tolerance passes as lines.

#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

#include "planner/trajectory/PathSource.hpp"

namespace nurbsd::planner {

struct LineRunFitterOptions {
  double tolerance_mm = 0.005;   // capped by the moves' blend tolerance; 0: no fitting
  double max_segment_mm = 1.0;   // longer moves are lines the program means as lines
  double max_turn_rad = 0.26;    // about 15 deg: a larger turn is a corner and ends a run
  std::size_t min_segments = 4;  // shorter runs pass as lines
  std::size_t max_segments = 500;
  double max_length_mm = 25.0;
};

struct LineRunFitterStats {
  std::size_t lines_in = 0;      // straight moves seen
  std::size_t lines_fitted = 0;  // of those, replaced by curves
  std::size_t curves = 0;        // fitted curves emitted
  std::size_t unfit_runs = 0;    // runs that found no curve within tolerance (passed as lines)
  double max_deviation_mm = 0.0; // largest measured deviation of a fitted curve
};

class LineRunFitter final : public PathSource {
 public:
  // Keeps a reference to source. Throws std::invalid_argument for options out of range.
  LineRunFitter(PathSource& source, const LineRunFitterOptions& options);

  std::optional<PathItem> next() override;
  const LineRunFitterStats& stats() const { return stats_; }

 private:
  bool fittable(const PathItem& item) const;
  // item (fittable) goes on from the line before without a corner.
  bool continues(const PathItem& before, const PathItem& item) const;
  // Fits the run (or passes it as lines) into ready_; cut: the next run continues this one.
  void flush(bool cut);

  PathSource* source_;
  LineRunFitterOptions options_;
  std::vector<PathItem> run_;
  double run_length_mm_ = 0.0;
  std::deque<PathItem> ready_;
  // A run cut by its bounds: the last line it fitted and its curve's end tangent, for the next run.
  std::optional<PathItem> cut_end_;
  std::optional<Eigen::Vector3d> continue_tangent_;
  bool done_ = false;
  LineRunFitterStats stats_;
};

}  // namespace nurbsd::planner
