#pragma once
// The one face every machine kind shows the planner: forward and inverse kinematics, the Jacobian
// and the joint limits. Cartesian positions are mm in the machine's base frame; joint values rad
// (revolute) or mm (linear). Every call is allocation-free and bounded, fit for the per-cycle path.
#include <Eigen/Geometry>
#include <span>

#include "kinematics/IkResult.hpp"
#include "kinematics/JointSpace.hpp"

namespace nurbsd::kinematics {

class Kinematics {
 public:
  virtual ~Kinematics() = default;

  // Joints (or motors, for a gantry) in command order, with their limits.
  virtual std::span<const JointLimit> joints() const = 0;
  int joint_count() const { return static_cast<int>(joints().size()); }

  // Degrees of freedom of the tool the machine controls: 3 (position only) or 6 (full pose).
  virtual int cartesian_dof() const = 0;

  // Tool pose for joint values q (q.size() == joint_count()).
  virtual Eigen::Isometry3d forward(const JointVector& q) const = 0;

  // Joint values reaching `pose`, continuous with `seed` (the previous setpoint): same branch,
  // angles unwrapped to the seed. On error q is left unspecified and the result says why.
  virtual IkResult inverse(const Eigen::Isometry3d& pose, const JointVector& seed, JointVector& q) const = 0;

  // Geometric Jacobian at q: tool-point twist in the base frame per joint rate (see JointSpace.hpp).
  virtual void jacobian(const JointVector& q, Jacobian& j) const = 0;

  // The first joint outside its travel, or -1 when all are inside.
  int first_joint_outside_travel(const JointVector& q) const {
    const auto limits = joints();
    for (int i = 0; i < static_cast<int>(limits.size()); ++i)
      if (!limits[i].contains(q[i])) return i;
    return -1;
  }
};

}  // namespace nurbsd::kinematics
