#include "kinematics/JointRates.hpp"

#include <Eigen/SVD>

namespace nurbsd::kinematics {

namespace {

// The Jacobian rows of the machine's Cartesian degrees of freedom. Both functions use this one SVD
// type: each JacobiSVD instantiation costs 15-40 s of compile time.
using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;

Rows used_rows(const Kinematics& kinematics, const JointVector& q) {
  Jacobian j;
  kinematics.jacobian(q, j);
  return j.topRows(kinematics.cartesian_dof());
}

}  // namespace

JointRatesResult joint_rates(const Kinematics& kinematics, const JointVector& q, const Twist& twist,
                             JointVector& rates, double min_singular) {
  const Rows used = used_rows(kinematics, q);
  const int rows = static_cast<int>(used.rows());
  const Eigen::JacobiSVD<Rows> svd(used, Eigen::ComputeThinU | Eigen::ComputeThinV);
  JointRatesResult result;
  result.smallest_singular = svd.singularValues().minCoeff();
  result.ok = result.smallest_singular > min_singular && used.rows() <= used.cols();
  if (result.ok) rates = svd.solve(twist.head(rows));
  return result;
}

int most_singular_joint(const Kinematics& kinematics, const JointVector& q) {
  const Eigen::JacobiSVD<Rows> svd(used_rows(kinematics, q), Eigen::ComputeFullV);
  int worst = 0;
  svd.matrixV().col(svd.matrixV().cols() - 1).cwiseAbs().maxCoeff(&worst);
  return worst;
}

}  // namespace nurbsd::kinematics
