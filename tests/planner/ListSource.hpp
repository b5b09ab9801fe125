#pragma once
// A PathSource over items written by a test: moves (curve, feed, G61, line) and stops.

#include <deque>
#include <memory>
#include <optional>

#include "planner/trajectory/PathSource.hpp"

namespace nurbsd::planner {

class ListSource : public PathSource {
 public:
  std::deque<PathItem> items;
  std::optional<PathItem> next() override {
    if (items.empty()) return std::nullopt;
    PathItem i = std::move(items.front());
    items.pop_front();
    return i;
  }
  PathItem& move(std::unique_ptr<const Curve> c, double feed, bool exact_stop = false, int line = 0) {
    PathItem i;
    i.table = std::make_unique<const ArcLengthTable>(*c);
    i.curve = std::move(c);
    i.feed_mm_s = feed;
    i.exact_stop = exact_stop;
    i.line = line;
    items.push_back(std::move(i));
    return items.back();
  }
  void stop(double seconds) {
    PathItem i;
    i.stop_s = seconds;
    items.push_back(std::move(i));
  }
};

}  // namespace nurbsd::planner
