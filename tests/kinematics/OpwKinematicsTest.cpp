#include "kinematics/OpwKinematics.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "KinematicsTestSupport.hpp"

namespace nurbsd::kinematics {
namespace {

using test::joints6;
using test::kMetre;
using test::kr6;
using test::orientation_error;
using test::position_error;

double angle_distance(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

// The KR6 R900 sixx's published OPW parameter set (as used with the opw_kinematics library).
TEST(OpwGeometry, Kr6ParametersMatchThePublishedSet) {
  const OpwParameters& p = kr6().geometry().parameters;
  EXPECT_NEAR(p.a1, 25, 1e-9);
  EXPECT_NEAR(p.a2, -35, 1e-9);
  EXPECT_NEAR(p.b, 0, 1e-9);
  EXPECT_NEAR(p.c1, 400, 1e-9);
  EXPECT_NEAR(p.c2, 455, 1e-9);
  EXPECT_NEAR(p.c3, 420, 1e-9);
  EXPECT_NEAR(p.c4, 80, 1e-9);
  EXPECT_EQ(p.signs, (std::array<int, 6>{-1, 1, 1, -1, 1, -1}));
  EXPECT_NEAR(std::abs(p.offsets[1]), M_PI / 2, 1e-12);
}

TEST(OpwGeometry, OffsetWristIsRejectedNamingTheJoint) {
  try {
    OpwKinematics k(test::ur5_chain());
    FAIL() << "UR5 accepted as OPW";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'wrist_3_joint'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wrist centre"), std::string::npos) << e.what();
  }
}

// Every branch of thousands of random poses maps back to the pose; the configuration the pose
// came from is always one of them.
TEST(OpwKinematics, AllEightBranchesRoundTrip) {
  std::mt19937_64 rng(5);
  std::array<int, 8> checked{};
  double worst_position = 0, worst_orientation = 0;
  const int poses = 4000;
  for (int k = 0; k < poses; ++k) {
    const JointVector q = test::random_joints(kr6(), rng, 0.05);
    const Eigen::Isometry3d pose = kr6().forward(q);
    OpwSolutions all;
    kr6().solve_all(pose, q, all);
    bool found_source = false;
    for (int b = 0; b < 8; ++b) {
      if (!all.valid[b]) continue;
      JointVector s(6);
      for (int j = 0; j < 6; ++j) s[j] = all.q[b][j];
      const Eigen::Isometry3d back = kr6().forward(s);
      ASSERT_LT(position_error(back, pose), 1e-9 * kMetre) << "pose " << k << " branch " << b;
      ASSERT_LT(orientation_error(back, pose), 1e-9) << "pose " << k << " branch " << b;
      worst_position = std::max(worst_position, position_error(back, pose));
      worst_orientation = std::max(worst_orientation, orientation_error(back, pose));
      ++checked[b];
      double d = 0;
      for (int j = 0; j < 6; ++j) d = std::max(d, angle_distance(s[j], q[j]));
      found_source = found_source || d < 1e-7;
    }
    EXPECT_TRUE(found_source) << "pose " << k;
  }
  for (int b = 0; b < 8; ++b) EXPECT_GT(checked[b], poses / 2) << "branch " << b;
  std::printf("%d poses, branches checked %d %d %d %d %d %d %d %d, worst %.3g mm, %.3g rad\n", poses, checked[0],
              checked[1], checked[2], checked[3], checked[4], checked[5], checked[6], checked[7], worst_position,
              worst_orientation);
}

TEST(OpwKinematics, InverseReturnsTheBranchOfTheSeed) {
  std::mt19937_64 rng(6);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (int k = 0; k < 3000; ++k) {
    const JointVector q = test::random_joints(kr6(), rng, 0.2);
    if (std::abs(q[4]) < 0.1) continue;  // J4/J6 share the rotation there; covered below
    JointVector seed = q;
    for (int j = 0; j < 6; ++j) seed[j] += noise(rng);
    JointVector got;
    ASSERT_TRUE(kr6().inverse(kr6().forward(q), seed, got)) << k;
    EXPECT_LT((got - q).cwiseAbs().maxCoeff(), 1e-8) << k;
  }
}

TEST(OpwKinematics, RoundTripNearAndAtTheWristSingularity) {
  std::mt19937_64 rng(7);
  for (const double a5 : {0.0, 1e-14, -1e-12, 1e-10, -1e-9, 1e-7, -1e-5, 1e-3}) {
    for (int k = 0; k < 500; ++k) {
      JointVector q = test::random_joints(kr6(), rng, 0.1);
      q[4] = a5;
      const Eigen::Isometry3d pose = kr6().forward(q);
      JointVector seed = q;
      seed[3] += 0.01;
      JointVector got;
      ASSERT_TRUE(kr6().inverse(pose, seed, got)) << a5;
      const Eigen::Isometry3d back = kr6().forward(got);
      EXPECT_LT(position_error(back, pose), 1e-9 * kMetre) << a5;
      EXPECT_LT(orientation_error(back, pose), 1e-9) << a5;
    }
  }
}

TEST(OpwKinematics, AtTheSingularityJ4KeepsTheSeedAndJ6TakesTheRest) {
  const JointVector q = joints6(0.3, -1.2, 1.0, 0.7, 0.0, -0.4);
  const Eigen::Isometry3d pose = kr6().forward(q);
  JointVector seed = q;
  seed[3] = 1.1;  // J4 anywhere: only J4 + J6 matters at J5 = 0 (the KR6's J4 and J6 axes both point -x)
  JointVector got;
  ASSERT_TRUE(kr6().inverse(pose, seed, got));
  EXPECT_DOUBLE_EQ(got[3], 1.1);
  EXPECT_NEAR(got[4], 0.0, 1e-12);
  EXPECT_NEAR(got[3] + got[5], q[3] + q[5], 1e-9);
  EXPECT_LT(orientation_error(kr6().forward(got), pose), 1e-9);
}

// A joint-space line through J5 = 0, sampled so one sample sits exactly on it: the seeded inverse
// follows the line, no wrist flip (J4 + pi, J5 -> -J5, J6 + pi) and no 2*pi jump.
TEST(OpwKinematics, ContinuousAcrossAPathThroughTheWristSingularity) {
  const JointVector from = joints6(-0.4, -1.4, 1.3, 2.9, 0.2, 3.0);
  const JointVector to = joints6(0.4, -1.2, 1.1, 3.2, -0.2, 3.6);  // J4 and J6 cross +pi
  const int steps = 400;
  JointVector seed = from;
  for (int i = 0; i <= steps; ++i) {
    const JointVector q = from + (to - from) * (static_cast<double>(i) / steps);
    JointVector got;
    const Eigen::Isometry3d pose = kr6().forward(q);
    ASSERT_TRUE(kr6().inverse(pose, seed, got)) << i;
    EXPECT_LT(position_error(kr6().forward(got), pose), 1e-9 * kMetre) << "step " << i;
    EXPECT_LT(orientation_error(kr6().forward(got), pose), 1e-9) << "step " << i;
    EXPECT_LT((got - seed).cwiseAbs().maxCoeff(), 0.01) << "jump at step " << i;
    if (q[4] == 0.0) {
      EXPECT_EQ(got[3], seed[3]) << "J4 held at the singular sample " << i;
    } else {
      EXPECT_LT((got - q).cwiseAbs().maxCoeff(), 1e-7) << "off the path at step " << i;
    }
    seed = got;
  }
}

// Wrist centre on joint 1's axis (arm folded over the base, tool straight up): the heading is
// free, so J1 keeps the seed and the rest of the arm still reaches the pose.
TEST(OpwKinematics, OnTheShoulderSingularityJ1KeepsTheSeed) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()) * kr6().forward(JointVector::Zero(6)).linear();
  pose.translation() = Eigen::Vector3d(0, 0, 1200 + 80);  // wrist centre at (0, 0, 1200)
  const JointVector seed = joints6(0.3, -1.6, 0.1, 0.2, 0.3, 0.1);
  JointVector got;
  const IkResult r = kr6().inverse(pose, seed, got);
  ASSERT_TRUE(r) << describe(r, kr6());
  EXPECT_DOUBLE_EQ(got[0], 0.3);
  EXPECT_LT(position_error(kr6().forward(got), pose), 1e-9 * kMetre);
  EXPECT_LT(orientation_error(kr6().forward(got), pose), 1e-9);
}

TEST(OpwKinematics, ContinuousBranchOverTheTravelLimitIsAnError) {
  const JointVector seed = joints6(2.95, -1.2, 1.0, 0.5, 0.8, 0.3);
  JointVector beyond = seed;
  beyond[0] = 3.0;  // 171.9 deg, A1 stops at 170
  JointVector got;
  const IkResult r = kr6().inverse(kr6().forward(beyond), seed, got);
  ASSERT_EQ(r.status, IkStatus::joint_limit);
  EXPECT_EQ(r.joint, 0);
  EXPECT_NE(describe(r, kr6()).find("joint_a1"), std::string::npos) << describe(r, kr6());
}

TEST(OpwKinematics, OutOfReachIsUnreachable) {
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1500, 200, 400);
  JointVector got;
  EXPECT_EQ(kr6().inverse(far, JointVector::Zero(6), got).status, IkStatus::unreachable);
}

}  // namespace
}  // namespace nurbsd::kinematics
