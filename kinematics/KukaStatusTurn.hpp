#pragma once
// KUKA's Status and Turn (the S and T of a POS/E6POS) for an OPW robot whose joint values are KUKA's
// axis values (the KR6 URDF's axis signs make them so), and the inverse-kinematics branch they select.
//   S bit 0: the wrist centre is behind axis 1 (x < 0 in the frame that turns with A1): overhead area.
//   S bit 1: A3 >= phi, phi the A3 angle with the arm stretched (A2, A3 and the wrist centre in line).
//   S bit 2: A5 <= 0.
//   T bit i: axis i+1 is negative.
// The three S bits are the OPW branch's shoulder, elbow and wrist choices; T picks the turn of each joint.

#include <optional>

#include "kinematics/OpwKinematics.hpp"

namespace nurbsd::kinematics {

class KukaStatusTurn {
 public:
  explicit KukaStatusTurn(const OpwKinematics& robot);

  int status(const JointVector& q) const;
  static int turn(const JointVector& q);
  double stretched_a3() const { return stretched_a3_; }  // phi, rad

  // The joint values reaching `pose` with Status `s`, each joint on the side of zero `t` gives (when
  // given) and otherwise unwrapped to the seed. unreachable when no branch has that status, joint_limit
  // when the turn puts a joint outside its travel.
  IkResult inverse(const Eigen::Isometry3d& pose, int s, std::optional<int> t, const JointVector& seed,
                   JointVector& q) const;

 private:
  const OpwKinematics* robot_;
  double stretched_a3_;
};

}  // namespace nurbsd::kinematics
