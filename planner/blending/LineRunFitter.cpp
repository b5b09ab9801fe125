#include "planner/blending/LineRunFitter.hpp"

#include <cmath>
#include <stdexcept>

#include "planner/geometry/Line.hpp"
#include "planner/blending/SplineFit.hpp"

namespace nurbsd::planner {

namespace {

const Line* as_line(const PathItem& item) { return dynamic_cast<const Line*>(item.curve.get()); }

Eigen::Vector3d direction(const Line& line) { return (line.end() - line.start()) / line.length(); }

double tolerance_of(const PathItem& item, const LineRunFitterOptions& options) {
  // The machine's fit tolerance, never more than the program allows its corners (G64 P / C_DIS).
  return item.blend_tolerance_mm > 0.0 ? std::min(item.blend_tolerance_mm, options.tolerance_mm) : options.tolerance_mm;
}

// Two consecutive moves of one run: the same motion settings, joined end to start.
bool same_settings(const PathItem& a, const PathItem& b) {
  return a.feed_mm_s == b.feed_mm_s && a.blend_tolerance_mm == b.blend_tolerance_mm && a.offset_mm == b.offset_mm &&
         a.max_orientation_speed_rad_s == b.max_orientation_speed_rad_s;
}

}  // namespace

LineRunFitter::LineRunFitter(PathSource& source, const LineRunFitterOptions& options)
    : source_(&source), options_(options) {
  const LineRunFitterOptions& o = options_;
  if (!(o.tolerance_mm >= 0.0 && std::isfinite(o.tolerance_mm)))
    throw std::invalid_argument("line run fitter: tolerance must be >= 0 mm and finite");
  if (!(o.max_segment_mm > 0.0) || !(o.max_length_mm > 0.0))
    throw std::invalid_argument("line run fitter: segment and run length bounds must be > 0 mm");
  if (!(o.max_turn_rad > 0.0 && o.max_turn_rad < M_PI))
    throw std::invalid_argument("line run fitter: the largest turn must lie in (0, pi) rad");
  if (o.min_segments < 2 || o.max_segments < o.min_segments)
    throw std::invalid_argument("line run fitter: needs 2 <= min_segments <= max_segments");
  run_.reserve(o.max_segments);
}

bool LineRunFitter::fittable(const PathItem& item) const {
  const Line* line = as_line(item);
  return line && !item.rapid && !item.exact_stop && !item.orientation && line->length() <= options_.max_segment_mm &&
         tolerance_of(item, options_) > 0.0;
}

bool LineRunFitter::continues(const PathItem& before, const PathItem& item) const {
  if (!fittable(item) || !same_settings(before, item)) return false;
  const Line& last = *as_line(before);
  const Line& line = *as_line(item);
  return (line.start() - last.end()).norm() <= 1e-9 && direction(last).dot(direction(line)) >= std::cos(options_.max_turn_rad);
}

std::optional<PathItem> LineRunFitter::next() {
  while (ready_.empty() && !done_) {
    std::optional<PathItem> item = source_->next();
    if (!item) {
      flush(false);
      done_ = true;
      break;
    }
    if (as_line(*item)) ++stats_.lines_in;
    if (!run_.empty() && !continues(run_.back(), *item)) flush(false);
    // After a run cut by its bounds, the next one goes on from its last line only if nothing turns.
    if (run_.empty() && cut_end_ && !continues(*cut_end_, *item)) continue_tangent_.reset();
    cut_end_.reset();
    if (!fittable(*item)) {
      ready_.push_back(std::move(*item));
      continue;
    }
    run_length_mm_ += as_line(*item)->length();
    run_.push_back(std::move(*item));
    if (run_.size() >= options_.max_segments || run_length_mm_ >= options_.max_length_mm) flush(true);
  }
  if (ready_.empty()) return std::nullopt;
  PathItem out = std::move(ready_.front());
  ready_.pop_front();
  return out;
}

void LineRunFitter::flush(bool cut) {
  if (run_.empty()) return;
  std::optional<PathItem> fitted;
  if (run_.size() >= options_.min_segments) {
    std::vector<Eigen::Vector3d> points{as_line(run_.front())->start()};
    for (const PathItem& item : run_) points.push_back(as_line(item)->end());
    SplineFitOptions fit_options;
    fit_options.tolerance_mm = tolerance_of(run_.front(), options_);
    fit_options.start_tangent = continue_tangent_;
    try {
      if (std::optional<SplineFit> fit = fit_spline(points, fit_options)) {
        auto curve = std::make_unique<const Nurbs>(std::move(fit->curve));
        PathItem item;
        item.table = std::make_unique<const ArcLengthTable>(*curve);
        item.curve = std::move(curve);
        const PathItem& last = run_.back();
        item.feed_mm_s = last.feed_mm_s;
        item.blend_tolerance_mm = last.blend_tolerance_mm;
        item.max_orientation_speed_rad_s = last.max_orientation_speed_rad_s;
        item.offset_mm = last.offset_mm;
        item.line = run_.front().line;
        auto lines = std::make_unique<SourceLines>();
        lines->u.assign(fit->parameters.begin(), fit->parameters.end() - 1);
        for (const PathItem& line : run_) lines->line.push_back(line.line);
        item.lines = std::move(lines);
        stats_.max_deviation_mm = std::max(stats_.max_deviation_mm, fit->deviation_mm);
        fitted = std::move(item);
      }
    } catch (const std::runtime_error&) {
      // No arc-length table (a cusp): the lines stay.
    }
    if (!fitted) ++stats_.unfit_runs;
  }
  continue_tangent_.reset();
  cut_end_.reset();
  if (fitted) {
    ++stats_.curves;
    stats_.lines_fitted += run_.size();
    if (cut) {
      const Curve& c = *fitted->curve;
      continue_tangent_ = c.derivatives(c.u_end(), 1).d1.normalized();
      cut_end_ = std::move(run_.back());
      run_.pop_back();
    }
    ready_.push_back(std::move(*fitted));
  } else {
    for (PathItem& item : run_) ready_.push_back(std::move(item));
  }
  run_.clear();
  run_length_mm_ = 0.0;
}

}  // namespace nurbsd::planner
