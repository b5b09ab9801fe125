// A long program streamed through Trajectory as nurbs-plan runs it, far enough along the path
// (metres, thousands of re-plans) for path lengths to round by more than the lookahead's
// profiles tolerate over a short move: CAM-like short lines into frequent exact stops, the mix
// that made ~7 % of the re-plans of the 1M-line CAM benchmark fail. A failed re-plan is a bug.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/geometry/Line.hpp"
#include "planner/trajectory/Trajectory.hpp"

namespace nurbsd::planner {
namespace {

using Eigen::Vector3d;

// Lines of 0.2 to 0.6 mm turning slowly in XY, every fifth ending in an exact stop; made on
// demand so the program is never held whole.
class ShortLineProgram : public PathSource {
 public:
  explicit ShortLineProgram(int moves) : moves_(moves) {}
  std::optional<PathItem> next() override {
    if (made_ == moves_) return std::nullopt;
    angle_ += 0.004;
    const Vector3d end = at_ + length_(rng_) * Vector3d(std::cos(angle_), std::sin(angle_), 0.0);
    PathItem item;
    item.curve = std::make_unique<Line>(at_, end);
    item.table = std::make_unique<const ArcLengthTable>(*item.curve);
    item.feed_mm_s = 20.0;  // F1200, the CAM benchmark's
    item.exact_stop = made_ % 5 == 4;
    item.line = ++made_;
    at_ = end;
    return item;
  }
  const Vector3d& end() const { return at_; }

 private:
  int moves_, made_ = 0;
  double angle_ = 0.0;
  Vector3d at_ = Vector3d::Zero();
  std::mt19937 rng_{7};
  std::uniform_real_distribution<double> length_{0.2, 0.6};
};

TEST(Trajectory, LongProgramOfShortMovesAndStopsNeverFailsAReplan) {
  ShortLineProgram program(8000);
  PathPlannerOptions o;
  o.limits.axes = {AxisLimit{300, 3000}, AxisLimit{300, 3000}, AxisLimit{150, 2000}};
  Trajectory trajectory(program, o, Vector3d::Zero());
  PathSetpoint sp;
  double v_max = 0.0;
  while (trajectory.next(sp)) v_max = std::max(v_max, sp.path.v);
  const PathPlannerStats& stats = trajectory.planner().stats();
  EXPECT_EQ(stats.failed_replans, 0u) << stats.first_failure;
  EXPECT_GT(stats.replans, 10000u);
  EXPECT_GT(stats.path_length_mm, 3000.0);
  EXPECT_TRUE(sp.last);
  EXPECT_LT((sp.machine - program.end()).norm(), 1e-9);
  EXPECT_LE(v_max, 20.0 * (1 + 1e-9));
}

}  // namespace
}  // namespace nurbsd::planner
