#pragma once
// Which source line each part of one curve came from, for a curve made of many program lines (a
// fitted run of short moves): line[k] from parameter u[k] up to u[k+1]. Looked up per cycle:
// a binary search, no allocation.

#include <algorithm>
#include <vector>

namespace nurbsd::planner {

struct SourceLines {
  std::vector<double> u;  // increasing, u.front() = the curve's u_begin
  std::vector<int> line;  // same size

  int at(double v) const {
    const auto k = std::upper_bound(u.begin(), u.end(), v) - u.begin();
    return line[static_cast<std::size_t>(std::max<std::ptrdiff_t>(k - 1, 0))];
  }
};

}  // namespace nurbsd::planner
