// Forward kinematics and Jacobian against Orocos KDL, built by kdl_parser from the same URDF.
#include <gtest/gtest.h>

#include <cstdio>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include "KinematicsTestSupport.hpp"
#include "kinematics/DampedLeastSquaresIk.hpp"

namespace nurbsd::kinematics {
namespace {

using test::kMetre;

KDL::Chain kdl_chain(const std::string& urdf, const std::string& base, const std::string& tip) {
  KDL::Tree tree;
  EXPECT_TRUE(kdl_parser::treeFromFile(test::machine_path(urdf), tree));
  KDL::Chain chain;
  EXPECT_TRUE(tree.getChain(base, tip, chain));
  return chain;
}

Eigen::Isometry3d to_eigen(const KDL::Frame& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
  t.translation() = kMetre * Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z());
  return t;
}

void compare_with_kdl(const std::string& urdf, const std::string& base, const std::string& tip, int samples) {
  const DampedLeastSquaresIk ours(SerialChain::from_urdf_file(test::machine_path(urdf), base, tip));
  const KDL::Chain chain = kdl_chain(urdf, base, tip);
  ASSERT_EQ(chain.getNrOfJoints(), 6u);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac_solver(chain);
  std::mt19937_64 rng(21);
  double worst_position = 0, worst_rotation = 0, worst_jacobian = 0;
  for (int k = 0; k < samples; ++k) {
    JointVector q(6);
    for (int i = 0; i < 6; ++i) q[i] = std::uniform_real_distribution<double>(-2 * M_PI, 2 * M_PI)(rng);
    KDL::JntArray kq(6);
    for (int i = 0; i < 6; ++i) kq(i) = q[i];
    KDL::Frame kf;
    ASSERT_GE(fk.JntToCart(kq, kf), 0);
    const Eigen::Isometry3d theirs = to_eigen(kf);
    const Eigen::Isometry3d mine = ours.forward(q);
    worst_position = std::max(worst_position, test::position_error(mine, theirs));
    worst_rotation = std::max(worst_rotation, (mine.linear() - theirs.linear()).cwiseAbs().maxCoeff());

    KDL::Jacobian kj(6);
    ASSERT_GE(jac_solver.JntToJac(kq, kj), 0);
    Jacobian j;
    ours.jacobian(q, j);
    for (int c = 0; c < 6; ++c)
      for (int r = 0; r < 6; ++r)
        worst_jacobian = std::max(worst_jacobian, std::abs(j(r, c) - (r < 3 ? kMetre : 1.0) * kj(r, c)));
  }
  std::printf("%s vs KDL over %d configurations: position %.3g mm, rotation %.3g, Jacobian %.3g\n", urdf.c_str(),
              samples, worst_position, worst_rotation, worst_jacobian);
  EXPECT_LT(worst_position, 1e-9 * kMetre) << urdf;
  EXPECT_LT(worst_rotation, 1e-12) << urdf;
  EXPECT_LT(worst_jacobian, 1e-9) << urdf;  // mm/rad: 1e-12 m
}

TEST(KdlPeer, Kr6ForwardKinematicsAndJacobianMatchKdl) { compare_with_kdl("kr6r900.urdf", "base_link", "tool0", 5000); }
TEST(KdlPeer, Ur5ForwardKinematicsAndJacobianMatchKdl) { compare_with_kdl("ur5.urdf", "world", "tool0", 5000); }

}  // namespace
}  // namespace nurbsd::kinematics
