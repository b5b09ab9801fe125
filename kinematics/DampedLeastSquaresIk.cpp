#include "kinematics/DampedLeastSquaresIk.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

namespace nurbsd::kinematics {

DampedLeastSquaresIk::DampedLeastSquaresIk(SerialChain chain, DampedLeastSquaresOptions options)
    : SerialRobot(std::move(chain)), options_(options) {
  if (options_.max_iterations < 1) throw std::invalid_argument("damped least squares: max_iterations < 1");
}

IkResult DampedLeastSquaresIk::inverse(const Eigen::Isometry3d& pose, const JointVector& seed, JointVector& q) const {
  const int n = joint_count();
  const double scale = 1.0 / options_.length_scale;
  q = seed;
  Jacobian jac;
  Eigen::Matrix<double, 6, 1> error = Eigen::Matrix<double, 6, 1>::Zero();
  double residual = 0.0;
  for (int iteration = 0; iteration <= options_.max_iterations; ++iteration) {
    const Eigen::Isometry3d now = chain_.forward(q);
    const Eigen::Vector3d dp = pose.translation() - now.translation();
    const Eigen::AngleAxisd dr(pose.linear() * now.linear().transpose());
    error.head<3>() = scale * dp;
    error.tail<3>() = dr.angle() * dr.axis();
    residual = error.norm();
    if (dp.norm() < options_.position_tolerance && std::abs(dr.angle()) < options_.orientation_tolerance) {
      if (const int j = first_joint_outside_travel(q); j >= 0) return {IkStatus::joint_limit, j, q[j]};
      return {};
    }
    if (iteration == options_.max_iterations) break;

    chain_.jacobian(q, jac);
    jac.topRows<3>() *= scale;
    // Damping ~ |error|^2: strong far from the goal, vanishing near it (quadratic convergence).
    const double damping = std::min(residual * residual, 1e-2) + 1e-12;
    const Eigen::Matrix<double, 6, 6> jjt = jac * jac.transpose() + damping * Eigen::Matrix<double, 6, 6>::Identity();
    JointVector step = JointVector::Zero(n);
    step.noalias() = jac.transpose() * jjt.ldlt().solve(error);
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > options_.max_step) step *= options_.max_step / largest;
    q.head(n) += step;
  }
  return {IkStatus::not_converged, -1, residual};
}

}  // namespace nurbsd::kinematics
