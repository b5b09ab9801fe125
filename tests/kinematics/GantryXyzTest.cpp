#include "kinematics/GantryXyz.hpp"

#include <gtest/gtest.h>

namespace nurbsd::kinematics {
namespace {

JointLimit axis_limit(const char* name, double min, double max) {
  JointLimit j;
  j.name = name;
  j.type = JointType::linear;
  j.min = min;
  j.max = max;
  j.max_velocity = 300;
  j.max_accel = 3000;
  return j;
}

// X; Y1 and Y2 (Y2 mirrored: Y = 600 - Y2); Z counting down (Z = -z) with a 10 mm offset.
GantryXyz dual_y_gantry() {
  return GantryXyz({axis_limit("X", 0, 600), axis_limit("Y1", 0, 600), axis_limit("Y2", 0, 600),
                    axis_limit("Z", 0, 150)},
                   {{0, 1.0, 0.0}, {1, 1.0, 0.0}, {1, -1.0, 600.0}, {2, -1.0, 10.0}});
}

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

TEST(GantryXyz, InverseDrivesBothYMotorsToTheSamePlace) {
  const GantryXyz g = dual_y_gantry();
  JointVector q;
  ASSERT_TRUE(g.inverse(at(120, 200, -40), JointVector::Zero(4), q));
  ASSERT_EQ(q.size(), 4);
  EXPECT_DOUBLE_EQ(q[0], 120.0);
  EXPECT_DOUBLE_EQ(q[1], 200.0);
  EXPECT_DOUBLE_EQ(q[2], 400.0);  // mirrored motor: 600 - 200
  EXPECT_DOUBLE_EQ(q[3], 50.0);   // -(-40 - 10)
  EXPECT_TRUE(g.forward(q).translation().isApprox(Eigen::Vector3d(120, 200, -40)));
}

TEST(GantryXyz, ForwardReadsTheMeanOfAnOutOfStepPair) {
  const GantryXyz g = dual_y_gantry();
  JointVector q(4);
  q << 0, 100, 490, 10;  // Y1 says 100, Y2 says 110
  EXPECT_DOUBLE_EQ(g.forward(q).translation().y(), 105.0);
}

TEST(GantryXyz, TravelLimitNamesTheMotor) {
  const GantryXyz g = dual_y_gantry();
  JointVector q;
  const IkResult r = g.inverse(at(100, 100, -170), JointVector::Zero(4), q);
  EXPECT_EQ(r.status, IkStatus::joint_limit);
  EXPECT_EQ(r.joint, 3);
  EXPECT_NE(describe(r, g).find("'Z'"), std::string::npos) << describe(r, g);
  EXPECT_NE(describe(r, g).find("180"), std::string::npos) << describe(r, g);
}

TEST(GantryXyz, JacobianMatchesFiniteDifferences) {
  const GantryXyz g = dual_y_gantry();
  JointVector q(4);
  q << 10, 20, 570, 30;
  Jacobian j;
  g.jacobian(q, j);
  for (int i = 0; i < 4; ++i) {
    JointVector dq = q;
    dq[i] += 1.0;
    const Eigen::Vector3d d = g.forward(dq).translation() - g.forward(q).translation();
    EXPECT_TRUE(j.col(i).head<3>().isApprox(d)) << i;
    EXPECT_TRUE(j.col(i).tail<3>().isZero());
  }
}

TEST(GantryXyz, RejectsAnAxisWithoutMotor) {
  EXPECT_THROW(GantryXyz({axis_limit("X", 0, 1), axis_limit("Y", 0, 1)}, {{0, 1, 0}, {1, 1, 0}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace nurbsd::kinematics
