// KUKA S and T on the KR6: hand-computed values, the eight OPW branches as eight statuses, and the
// round trip joints -> (pose, S, T) -> joints on random configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "KinematicsTestSupport.hpp"
#include "kinematics/KukaStatusTurn.hpp"

namespace nurbsd::kinematics {
namespace {

using test::joints6;
using test::kr6;
constexpr double deg = std::numbers::pi / 180.0;

TEST(KukaStatusTurn, HandValues) {
  const KukaStatusTurn st(kr6());
  // Stretched arm: the wrist centre 35 mm above the forearm's A3 line, 420 mm out (KR6 data sheet).
  EXPECT_NEAR(st.stretched_a3(), std::atan2(35.0, 420.0), 1e-12);
  // KUKA's home with the wrist bent: basic area, elbow up, A5 > 0 -> S 'B010'; A2 < 0 -> T 'B000010'.
  const JointVector home = joints6(0, -90 * deg, 90 * deg, 0, 45 * deg, 0);
  EXPECT_EQ(st.status(home), 2);
  EXPECT_EQ(KukaStatusTurn::turn(home), 2);
  const JointVector flipped = joints6(30 * deg, -90 * deg, 90 * deg, 10 * deg, -45 * deg, -20 * deg);
  EXPECT_EQ(st.status(flipped), 6);
  EXPECT_EQ(KukaStatusTurn::turn(flipped), 2 | 16 | 32);
  // Elbow below the stretched line: bit 1 clear.
  EXPECT_EQ(st.status(joints6(0, -90 * deg, -30 * deg, 0, 45 * deg, 0)) & 2, 0);
  // Upper arm leaned back past vertical so the wrist centre is behind axis 1: overhead, bit 0.
  EXPECT_EQ(st.status(joints6(0, -150 * deg, 30 * deg, 0, 45 * deg, 0)) & 1, 1);
}

TEST(KukaStatusTurn, EveryOpwBranchHasItsOwnStatus) {
  const KukaStatusTurn st(kr6());
  std::mt19937_64 rng(6);
  int poses = 0;
  for (int k = 0; k < 500; ++k) {
    const JointVector q = test::random_joints(kr6(), rng, 0.1);
    OpwSolutions all;
    kr6().solve_all(kr6().forward(q), q, all);
    std::set<int> seen;
    int valid = 0;
    for (int b = 0; b < 8; ++b) {
      if (!all.valid[b]) continue;
      JointVector v(6);
      for (int i = 0; i < 6; ++i) v[i] = std::remainder(all.q[b][i], 2 * std::numbers::pi);
      if (std::abs(v[4]) < 1e-6) continue;  // wrist singular: both wrist branches coincide
      ++valid;
      seen.insert(st.status(v));
    }
    EXPECT_EQ(static_cast<int>(seen.size()), valid) << k;
    if (valid == 8) ++poses;
  }
  EXPECT_GT(poses, 100) << "enough poses reach all eight branches";
}

TEST(KukaStatusTurn, PoseWithStatusAndTurnGivesBackTheJoints) {
  const KukaStatusTurn st(kr6());
  std::mt19937_64 rng(7);
  double worst = 0;
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const JointVector q = test::random_joints(kr6(), rng, 0.05);
    if (std::abs(q[4]) < 1e-3 || std::abs(std::remainder(q[2] - st.stretched_a3(), 2 * std::numbers::pi)) < 1e-3)
      continue;  // singular: the status bit is on its edge
    bool near_zero = false;
    for (int i = 0; i < 6; ++i) near_zero = near_zero || std::abs(q[i]) < 1e-6;
    if (near_zero) continue;
    const JointVector seed = test::random_joints(kr6(), rng);  // unrelated: S and T alone decide
    JointVector got(6);
    const IkResult r = st.inverse(kr6().forward(q), st.status(q), KukaStatusTurn::turn(q), seed, got);
    ASSERT_TRUE(r) << describe(r, kr6()) << " at " << k;
    worst = std::max(worst, (got - q).cwiseAbs().maxCoeff());
    ++checked;
  }
  EXPECT_GT(checked, 1500);
  EXPECT_LT(worst, 1e-9) << "rad";
}

TEST(KukaStatusTurn, StatusNoBranchHasIsUnreachable) {
  const KukaStatusTurn st(kr6());
  // Straight out at full reach only the stretched elbow exists; ask a pose far outside: no branch.
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(5000, 0, 0);
  JointVector got(6);
  EXPECT_EQ(st.inverse(far, 2, std::nullopt, joints6(0, -1.5, 1.5, 0, 0.5, 0), got).status, IkStatus::unreachable);
}

}  // namespace
}  // namespace nurbsd::kinematics
