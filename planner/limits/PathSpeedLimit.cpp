#include "planner/limits/PathSpeedLimit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace nurbsd::planner {

std::string check_segment(const PathSegment& seg) {
  if (!(std::isfinite(seg.length) && seg.length > 0.0))
    return fmt::format("segment length must be finite and > 0, got {}", seg.length);
  if (!(std::isfinite(seg.feed) && seg.feed > 0.0))
    return fmt::format("segment feed must be finite and > 0, got {}", seg.feed);
  if (!(seg.junction_v_max >= 0.0))  // +inf allowed: a tangent join with no limit of its own
    return fmt::format("junction speed limit must be >= 0, got {}", seg.junction_v_max);
  double s = 0.0;
  for (const SpeedLimitInterval& in : seg.limits) {
    if (!(in.s_end > s)) return fmt::format("speed limit intervals must have increasing ends, got {} after {}", in.s_end, s);
    if (!(in.v_max > 0.0)) return fmt::format("interval speed limit must be > 0, got {}", in.v_max);
    s = in.s_end;
  }
  if (!seg.limits.empty() && std::abs(s - seg.length) > 1e-9 * seg.length)
    return fmt::format("speed limit intervals end at {}, the segment at {}", s, seg.length);
  return {};
}

void PathSpeedLimit::append(const PathSegment& seg) {
  if (const std::string err = check_segment(seg); !err.empty()) throw std::invalid_argument(err);
  const double inf = std::numeric_limits<double>::infinity();
  const double start = end_;
  bool first = true;
  auto add = [&](double s_end, double v_max, bool last) {
    Section sec{end_, s_end, std::min(v_max, machine_v_max_), seg.feed, last ? seg.junction_v_max : inf, last};
    // Equal neighbours inside one segment are one section: fewer boundaries to plan over.
    if (!first && sections_.back().hard == sec.hard)
      sections_.back().s_end = s_end, sections_.back().junction = sec.junction, sections_.back().segment_end = last;
    else
      sections_.push_back(sec);
    first = false;
    end_ = s_end;
  };
  if (seg.limits.empty()) {
    add(start + seg.length, inf, true);
  } else {
    for (std::size_t i = 0; i < seg.limits.size(); ++i) {
      const bool last = i + 1 == seg.limits.size();
      add(last ? start + seg.length : start + seg.limits[i].s_end, seg.limits[i].v_max, last);
    }
  }
  ++segments_;
}

void PathSpeedLimit::limit_last_junction(double v) {
  if (!(v >= 0.0)) throw std::invalid_argument(fmt::format("junction speed limit must be >= 0, got {}", v));
  if (!sections_.empty() && sections_.back().segment_end) sections_.back().junction = std::min(sections_.back().junction, v);
}

void PathSpeedLimit::drop_before(double s) {
  while (!sections_.empty() && sections_.front().s_end <= s) {
    if (sections_.front().segment_end && segments_ > 0) --segments_;
    sections_.pop_front();
  }
}

void PathSpeedLimit::truncate_at(double s) {
  while (!sections_.empty() && sections_.back().s_begin >= s) sections_.pop_back();
  if (!sections_.empty() && sections_.back().s_end > s) {
    sections_.back().s_end = s;
    sections_.back().junction = 0.0;  // the path ends here now: a stop
  }
  end_ = std::min(end_, s);
}

std::size_t PathSpeedLimit::section_at(double s) const {
  auto it = std::upper_bound(sections_.begin(), sections_.end(), s,
                             [](double x, const Section& sec) { return x < sec.s_end; });
  return static_cast<std::size_t>(it - sections_.begin());
}

}  // namespace nurbsd::planner
