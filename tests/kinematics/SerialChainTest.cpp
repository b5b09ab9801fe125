#include "kinematics/SerialChain.hpp"

#include <gtest/gtest.h>

#include "KinematicsTestSupport.hpp"

namespace nurbsd::kinematics {
namespace {

using test::joints6;
using test::kr6_chain;
using test::ur5_chain;

TEST(SerialChain, ReadsTheKr6JointsWithTheirLimits) {
  const SerialChain c = kr6_chain();
  ASSERT_EQ(c.size(), 6);
  EXPECT_EQ(c.joints()[0].limit.name, "joint_a1");
  EXPECT_EQ(c.joints()[5].limit.name, "joint_a6");
  EXPECT_NEAR(c.joints()[1].limit.min, -190 * M_PI / 180, 1e-12);
  EXPECT_NEAR(c.joints()[2].limit.max, 156 * M_PI / 180, 1e-12);
  EXPECT_NEAR(c.joints()[5].limit.max_velocity, 615 * M_PI / 180, 1e-12);
  EXPECT_TRUE(std::isinf(c.joints()[0].limit.max_accel));  // URDF has none
  EXPECT_TRUE(c.joints()[3].axis.isApprox(Eigen::Vector3d(-1, 0, 0)));
}

// Closed-form positions from the KR6's link lengths (400, 25, 455, 35, 420, 80 mm).
TEST(SerialChain, Kr6ForwardMatchesTheLinkLengths) {
  const SerialChain c = kr6_chain();
  const Eigen::Isometry3d zero = c.forward(JointVector::Zero(6));
  EXPECT_TRUE(zero.translation().isApprox(Eigen::Vector3d(980, 0, 435), 1e-12));
  EXPECT_TRUE(zero.linear().col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));  // flange faces forward

  // A1 = +90 deg turns about -z: the arm points to -y.
  EXPECT_TRUE(c.forward(joints6(M_PI / 2, 0, 0, 0, 0, 0)).translation().isApprox(Eigen::Vector3d(0, -980, 435), 1e-12));
  // A2 = -90 deg raises the upper arm; the 35 mm elbow offset then points backwards.
  const Eigen::Isometry3d up = c.forward(joints6(0, -M_PI / 2, 0, 0, 0, 0));
  EXPECT_TRUE(up.translation().isApprox(Eigen::Vector3d(-10, 0, 1355), 1e-12));
  EXPECT_TRUE(up.linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(SerialChain, FoldsFixedJointsAtBothEnds) {
  const SerialChain from_world = ur5_chain();
  const SerialChain from_base = SerialChain::from_urdf_file(test::machine_path("ur5.urdf"), "base_link", "tool0");
  ASSERT_EQ(from_world.size(), 6);
  EXPECT_EQ(from_world.joints()[0].limit.name, "shoulder_pan_joint");
  Eigen::Isometry3d pedestal = Eigen::Isometry3d::Identity();
  pedestal.translation() = Eigen::Vector3d(0, 0, 300);
  pedestal.rotate(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()));
  std::mt19937_64 rng(1);
  for (int k = 0; k < 100; ++k) {
    JointVector q(6);
    for (int i = 0; i < 6; ++i) q[i] = std::uniform_real_distribution<double>(-3, 3)(rng);
    EXPECT_TRUE((pedestal * from_base.forward(q)).isApprox(from_world.forward(q), 1e-12));
  }
}

TEST(SerialChain, JacobianMatchesCentralDifferences) {
  std::mt19937_64 rng(2);
  for (const SerialChain& c : {kr6_chain(), ur5_chain()}) {
    for (int k = 0; k < 50; ++k) {
      JointVector q(6);
      for (int i = 0; i < 6; ++i) q[i] = std::uniform_real_distribution<double>(-2, 2)(rng);
      Jacobian j;
      c.jacobian(q, j);
      const double h = 1e-6;
      for (int i = 0; i < 6; ++i) {
        JointVector qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const Eigen::Isometry3d p = c.forward(qp), m = c.forward(qm);
        const Eigen::Vector3d v = (p.translation() - m.translation()) / (2 * h);
        const Eigen::AngleAxisd w(p.linear() * m.linear().transpose());
        EXPECT_LT((j.col(i).head<3>() - v).norm(), 1e-5) << i;
        EXPECT_LT((j.col(i).tail<3>() - w.angle() * w.axis() / (2 * h)).norm(), 1e-7) << i;
      }
    }
  }
}

const char* kTwoLinkUrdf = R"(<robot name="r">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="lift" type="%s"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>%s</joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="0"/></joint>
</robot>)";

std::string two_link(const char* type, const char* limit) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, kTwoLinkUrdf, type, limit);
  return buf;
}

void expect_error(const std::string& xml, const std::string& base, const std::string& tip, const std::string& needle) {
  try {
    SerialChain::from_urdf_string(xml, base, tip, "robot.urdf");
    ADD_FAILURE() << "no error, expected one mentioning " << needle;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("robot.urdf"), std::string::npos) << e.what();
  }
}

TEST(SerialChain, ErrorsNameTheFileAndWhatIsWrong) {
  const char* limit = R"(<limit lower="-1" upper="1" velocity="1" effort="0"/>)";
  EXPECT_NO_THROW(SerialChain::from_urdf_string(two_link("revolute", limit), "a", "c", "robot.urdf"));
  expect_error(two_link("prismatic", limit), "a", "c", "'lift' is not revolute");
  expect_error(two_link("revolute", ""), "a", "c", "not a valid URDF");  // urdfdom insists on <limit>
  expect_error(two_link("revolute", limit), "a", "nowhere", "no link named 'nowhere'");
  expect_error(two_link("revolute", limit), "c", "a", "is not below link 'c'");
  expect_error("<robot", "a", "c", "not a valid URDF");
}

}  // namespace
}  // namespace nurbsd::kinematics
