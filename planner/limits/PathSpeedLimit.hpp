#pragma once
// The speed limit along the known path as the lookahead sees it: a piecewise-constant function
// of the path length s, built from segments that each bring their own limits (what the chord
// error, centripetal and axis limits of a curve give over its table intervals), their
// programmed feed and the limit of the junction at their end. No geometry here: that is what
// lets the lookahead be planned and tested before the curves are wired in.

#include <cstddef>
#include <deque>
#include <string>
#include <vector>

namespace nurbsd::planner {

// A stretch of a segment, up to s_end (measured from the segment's start), limited to v_max.
struct SpeedLimitInterval {
  double s_end = 0.0;  // mm
  double v_max = 0.0;  // mm/s
};

struct PathSegment {
  double length = 0.0;  // mm, > 0
  double feed = 0.0;    // programmed feed, mm/s, > 0; the only limit the feed override scales
  // Ordered, increasing s_end, the last one ending at length; empty = no limit but the feed.
  std::vector<SpeedLimitInterval> limits;
  double junction_v_max = 0.0;  // speed allowed where this segment meets the next, >= 0
};

// Empty when the segment is usable, else what is wrong with it.
std::string check_segment(const PathSegment& segment);

class PathSpeedLimit {
 public:
  // One constant-limit stretch [s_begin, s_end) of the path, in path length from the start.
  struct Section {
    double s_begin = 0.0;
    double s_end = 0.0;
    double hard = 0.0;      // geometric and machine limit; never exceeded
    double feed = 0.0;      // programmed feed, scaled by the override
    double junction = 0.0;  // limit at s_end: the junction's, or +inf inside a segment
    bool segment_end = false;
  };

  // An empty path starting at path length s_start; no section is faster than machine_v_max.
  explicit PathSpeedLimit(double machine_v_max, double s_start = 0.0)
      : machine_v_max_(machine_v_max), end_(s_start) {}

  // Adds a segment at the end of the path (check_segment must pass; throws otherwise).
  void append(const PathSegment& segment);
  // Lowers the junction at the end of the last segment to v (what only the next segment shows, such
  // as the step of a robot's joint rates into it); nothing when that segment is gone already.
  void limit_last_junction(double v);
  // Forgets the sections that end at or before s.
  void drop_before(double s);
  // Forgets the path beyond s (s inside or at the end of a section).
  void truncate_at(double s);

  double begin() const { return sections_.empty() ? end_ : sections_.front().s_begin; }
  double end() const { return end_; }
  std::size_t size() const { return sections_.size(); }
  std::size_t segments() const { return segments_; }
  const Section& operator[](std::size_t k) const { return sections_[k]; }
  // The section that contains s (s_begin <= s < s_end); size() when s is at or past the end.
  std::size_t section_at(double s) const;

  static double cap(const Section& section, double override) {
    const double f = section.feed * override;
    return f < section.hard ? f : section.hard;
  }

 private:
  double machine_v_max_;
  std::deque<Section> sections_;
  double end_;
  std::size_t segments_ = 0;  // segments that still have a section in the window
};

}  // namespace nurbsd::planner
