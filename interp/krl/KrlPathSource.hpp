#pragma once
// The planner's PathSource over a KRL program on a 6R robot: pulls blocks from KrlInterpreter on
// demand and hands out PathItems in machine coordinates (the robot's base), like ProgramPathSource
// does for G-code.
//   LIN / CIRC / SPLINE / NURBS: the curves of robot_segments(), each with its orientation
//     (planner::make_rotational_interpolation of the $ORI_TYPE mode; $CIRC_TYPE #PATH on a CIRC or
//     SCIRC: planner::make_path_relative_orientation), feed $VEL.CP, orientation speed limit the
//     smaller of $VEL.ORI1 / $VEL.ORI2, blend tolerance $APO.CDIS when approximated (C_DIS) and a
//     Cartesian motion follows (before a PTP, a WAIT or END the motion ends at rest, as on a KUKA).
//   PTP: a planner::JointMove (start joints -> target joints, target through the inverse kinematics
//     with S/T when given) on a virtual line of planner::joint_move_length (shares $VEL_AXIS / $ACC_AXIS).
//   A LIN (SLIN) that only turns the tool, and the turn where a motion's own start orientation is not
//     the tool's (X_TANGENT_POSE: tool X onto the tangent) after a motion that does not blend into it:
//     a planner::make_turn_on_spot within $VEL.ORI1/2 and the smaller of $ACC.ORI1/2 and the machine's
//     [path] max_orientation_accel_deg_s2, at rest at both ends.
//   WAIT SEC t: a stop of t.
// $BASE maps program poses into the robot's base; $TOOL must be $NULLFRAME, which is the machine
// file's own tool ([kinematics] tool_xyz_mm / tool_rpy_deg). $ACC.CP below the machine's path
// acceleration and C_DIS on a PTP are errors at the motion (file:line:col); so is a pose the robot
// cannot reach along a Cartesian motion (checked at samples). The program starts where the robot
// stands (KrlRobot::start_joints and its forward kinematics).

#include <cstddef>
#include <deque>
#include <optional>

#include "interp/krl/KrlInterpreter.hpp"
#include "kinematics/Kinematics.hpp"
#include "planner/limits/MotionLimits.hpp"
#include "planner/trajectory/PathSource.hpp"

namespace nurbsd::interp::krl {

struct KrlRobot {
  const kinematics::Kinematics* kinematics = nullptr;  // 6 joints, cartesian_dof() == 6
  planner::MotionLimits limits;                 // the machine's path limits
  kinematics::JointVector start_joints;                // where the robot stands before the program
  // Run from a line (KrlLineSelection.hpp): the interpreter reads every statement before this line,
  // so the settings, variables and last target are the program's own there, but the motions and waits
  // it hands out before it are dropped; the first one planned starts from start_joints, at rest.
  int first_line = 0;
};

class KrlPathSource final : public planner::PathSource {
 public:
  // Keeps references to interpreter and robot.kinematics. Throws std::invalid_argument for a robot
  // that is not a 6R with a full pose.
  KrlPathSource(KrlInterpreter& interpreter, const KrlRobot& robot);

  std::optional<planner::PathItem> next() override;

  std::size_t blocks() const { return blocks_; }  // motions and waits read
  std::size_t moves() const { return moves_; }    // items with a curve (PTP included)

 private:
  void read(const RobotBlock& block);
  void joint_move(const RobotBlock& block, const PtpMove& ptp);
  void cartesian(const RobotBlock& block);
  // The robot's joints along a planned Cartesian item (continuous from joints_), for the next PTP's start.
  void follow(const planner::PathItem& item, const SourceLocation& at);
  // Appends a turn on the spot from the tool's orientation to `to` (nothing for a turn under kMinTurnRad).
  void turn(const Eigen::Quaterniond& to, const RobotModal& m, const SourceLocation& at, const char* name);

  KrlInterpreter* interpreter_;
  KrlRobot robot_;
  kinematics::JointVector joints_;          // where the last item ends
  Eigen::Isometry3d tool_;           // its tool pose in the robot's base, KUKA's tool axes (X forward)
  std::deque<planner::PathItem> ready_;  // items read, at least the last block's until the next is read
  bool ended_ = false;                   // the interpreter is at END
  bool last_blends_ = false;             // the last Cartesian item may blend into the next (C_DIS)
  std::size_t blocks_ = 0, moves_ = 0;
};

}  // namespace nurbsd::interp::krl
