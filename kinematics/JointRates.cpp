#include "kinematics/JointRates.hpp"

#include <Eigen/SVD>

namespace nurbsd::kinematics {

JointRatesResult joint_rates(const Kinematics& kinematics, const JointVector& q, const Twist& twist,
                             JointVector& rates, double min_singular) {
  Jacobian j;
  kinematics.jacobian(q, j);
  const int rows = kinematics.cartesian_dof();
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;
  const Rows used = j.topRows(rows);
  const Eigen::JacobiSVD<Rows> svd(used, Eigen::ComputeThinU | Eigen::ComputeThinV);
  JointRatesResult result;
  result.smallest_singular = svd.singularValues().minCoeff();
  result.ok = result.smallest_singular > min_singular && used.rows() <= used.cols();
  if (result.ok) rates = svd.solve(twist.head(rows));
  return result;
}

}  // namespace nurbsd::kinematics
