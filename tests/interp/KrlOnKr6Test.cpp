// A KRL program with every motion statement, planned for the KR6 R900 motion by motion: KRL blocks ->
// curves and orientation modes -> trapezoidal profile bounded by $VEL.CP, $ACC.CP and $VEL.ORI ->
// poses per 1 ms cycle -> joints through the OPW inverse (S/T for the Cartesian PTP). Checked at every
// cycle: the path speed and the orientation speed inside their limits, the joints continuous, the
// mode's definition (X_TANGENT_POSE: tool X on the tangent; FULL_POSE: angle linear in path length),
// and every motion ending on its programmed pose.
// Not here: C_DIS blending and the lookahead across motions (each motion runs rest to rest), PTP's
// joint-space interpolation (the PTP target joints are checked, then taken as reached).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>

#include "interp/krl/KrlInterpreter.hpp"
#include "interp/krl/KukaFrame.hpp"
#include "interp/krl/RobotPath.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "kinematics/KukaStatusTurn.hpp"
#include "kinematics/OpwKinematics.hpp"
#include "planner/limits/OrientationSpeedLimit.hpp"
#include "planner/trajectory/PoseInterpolator.hpp"
#include "planner/lookahead/TrapezoidalProfile.hpp"

namespace nurbsd::interp::krl {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180;
constexpr double cycle = 1e-3;

const std::string kProgramTemplate = R"(&ACCESS RVP
&REL 1
DEF every_motion()
  ; work frame in front of the robot, tool = flange
  DECL E6AXIS home = {A1 0, A2 -90, A3 90, A4 0, A5 45, A6 0, E1 0}
  DECL POS start = {X 0, Y 0, Z 0, A 175, B 60, C 170, S 'B010', T 'B001010'}
  DECL FRAME mid
  mid = {X 10, Y -50, Z 20, MID_ABC}
  $BASE = {X 450, Y 0, Z 250, A 0, B 0, C 0}
  $TOOL = $NULLFRAME
  $VEL_AXIS[1] = 50
  $ACC_AXIS[1] = 50
  PTP home
  PTP start C_DIS
  $VEL.CP = 0.2
  $ACC.CP = 2.0
  $VEL.ORI1 = 40
  $VEL.ORI2 = 60
  $APO.CDIS = 1.5
  $ORI_TYPE = #Z_POSE
  LIN {X 40, Y -40, Z 20, A 165, B 50, C 160} C_DIS
  $ORI_TYPE = #VAR
  $CIRC_TYPE = #BASE
  CIRC {X 70, Y 0, Z 20}, {X 40, Y 40, Z 20, A 180, B 60, C 180}
  $ORI_TYPE = #CONSTANT
  SPLINE
    SPL {X 0, Y 60, Z 10}
    SPL {X -40, Y 30, Z 0}
    SLIN {X -40, Y -20, Z 0}
    SCIRC {X -20, Y -40, Z 0}, {X 0, Y -20, Z 0}
  ENDSPLINE
  WAIT SEC 0.25
  $ORI_TYPE = #Z_POSE_NO_SPIN
  NURBS DEGREE 3
    NCP {X 0, Y -20, Z 0}
    NCP {X 20, Y -10, Z 0} W 2
    NCP {X 30, Y 10, Z 10}
    NCP {X 40, Y -40, Z 20, A 180, B 45, C 180}
    KNOTS 0, 0, 0, 0, 1, 1, 1, 1
  ENDNURBS
  $ORI_TYPE = #FULL_POSE
  LIN mid
  $ORI_TYPE = #X_TANGENT_POSE
  LIN {X 0, Y 0, Z 0}
  $ORI_TYPE = #FIXED_ORIENT
  LIN {X 10}
END
)";

// X_TANGENT_POSE: Z normal to a surface facing the robot (tilted 40 degrees from straight down towards
// it: straight down in front of the KR6 is within 20 degrees of the wrist singularity).
const Eigen::Vector3d kSurfaceNormal(-std::sin(40 * deg), 0, -std::cos(40 * deg));

// The program, with `mid` given the orientation the X_TANGENT_POSE line from it to the origin starts
// with (tool X, in the paper's frame, along the line): the programmer aligns the tool before such a
// motion, or its first cycle turns the tool onto the tangent at once.
std::string program() {
  const Eigen::Vector3d d = (Eigen::Vector3d(0, 0, 0) - Eigen::Vector3d(10, -50, 20)).normalized();
  const Eigen::Vector3d z = (kSurfaceNormal - kSurfaceNormal.dot(d) * d).normalized();
  Eigen::Matrix3d paper;
  paper << d, z.cross(d), z;
  const Eigen::Vector3d abc = abc_deg_of(paper * Eigen::AngleAxisd(-pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix());
  std::string text = kProgramTemplate;
  char mid[96];
  std::snprintf(mid, sizeof mid, "A %.12f, B %.12f, C %.12f", abc.x(), abc.y(), abc.z());
  text.replace(text.find("MID_ABC"), 7, mid);
  return text;
}

struct Totals {
  int motions = 0, cycles = 0;
  double worst_speed_ratio = 0, worst_ori_ratio = 0, worst_joint_step_ratio = 0, worst_x_tangent = 0;
  double worst_full_pose_angle = 0, worst_end_position = 0, worst_end_orientation = 0;
  int worst_joint_line = 0;
};

TEST(KrlOnKr6, EveryMotionPlannedPerCycleWithinItsLimits) {
  const kinematics::MachineKinematics machine = machine::load_machine_kinematics(std::string(NURBSD_SOURCE_DIR) + "/machines/kr6r900.toml");
  const auto& robot = dynamic_cast<const kinematics::OpwKinematics&>(*machine.kinematics);
  const kinematics::KukaStatusTurn status_turn(robot);
  std::istringstream text(program());
  KrlInterpreter krl(text, "every_motion.src");

  kinematics::JointVector q(6), seed(6);
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // tool pose in $BASE, KUKA axes
  Totals t;
  int waits = 0;
  const auto flange = [](const RobotBlock& b, const Eigen::Vector3d& p, const Eigen::Quaterniond& tool_z) {
    // tool_z is KUKA's tool frame turned Z-forward (= URDF tool0 for $TOOL = $NULLFRAME).
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = tool_z.toRotationMatrix();
    pose.translation() = p;
    return b.modal.base * pose;
  };
  while (auto block = krl.next_block()) {
    const RobotBlock& b = *block;
    if (const auto* ptp = std::get_if<PtpMove>(&b.payload)) {
      if (const auto* j = std::get_if<JointTarget>(&ptp->target)) {
        for (int i = 0; i < 6; ++i) q[i] = j->deg[i] * deg;
        tool = b.modal.base.inverse() * robot.forward(q) *
               Eigen::AngleAxisd(-pi / 2, Eigen::Vector3d::UnitY());  // tool0 -> KUKA flange axes
      } else {
        const auto& pose = std::get<RobotPose>(ptp->target);
        const Eigen::Isometry3d goal = flange(b, pose.frame.translation(), kuka_tool_z_frame(pose.frame.linear()));
        kinematics::JointVector got(6);
        { const auto rr = status_turn.inverse(goal, *pose.status, pose.turn, q, got); ASSERT_TRUE(rr) << kinematics::describe(rr, robot); }
        std::cout << "PTP S/T joints (deg): " << (got / deg).transpose() << "\n";
        EXPECT_EQ(status_turn.status(got), 2);
        EXPECT_EQ(kinematics::KukaStatusTurn::turn(got), 10);
        q = got;
        tool = pose.frame;
      }
      continue;
    }
    if (std::holds_alternative<WaitTime>(b.payload)) {
      ++waits;
      continue;
    }
    const double w_max = std::min(*b.modal.vel_ori1_deg_s, *b.modal.vel_ori2_deg_s) * deg;
    for (const RobotSegment& seg : robot_segments(b, tool)) {
      const planner::ArcLengthTable table(*seg.curve);
      planner::RotationalInterpolationInput in;
      in.mode = b.modal.orientation;
      in.start = seg.start_orientation;
      in.target = seg.target_orientation;
      in.path_length_mm = table.length();
      in.reference = {planner::TangentReference::Kind::surface_normal, kSurfaceNormal};
      const auto orientation = planner::make_rotational_interpolation(in, *seg.curve);
      const double v_max = std::min(*b.modal.vel_cp_mm_s, planner::orientation_speed_limit(*orientation, table, w_max));
      planner::TrapezoidalProfile profile;
      ASSERT_TRUE(planner::TrapezoidalProfile::calculate({table.length(), 0, 0, {v_max, *b.modal.acc_cp_mm_s2, 0}}, profile).ok());
      planner::BlockInterpolator position(table, profile, {cycle, 0.0, {}});
      planner::PoseInterpolator poses(position, table, *orientation);
      // The orientation the motion starts from: under X_TANGENT_POSE a start off the tangent would show
      // here as an orientation jump in the first cycle.
      Eigen::Quaterniond previous = seg.start_orientation;
      planner::PoseSetpoint p;
      while (!poses.done()) {
        p = poses.next();
        ++t.cycles;
        seed = q;
        const kinematics::IkResult r = robot.inverse(flange(b, p.path.point, p.orientation), seed, q);
        ASSERT_TRUE(r) << kinematics::describe(r, robot) << " at " << seg.source.line << ":" << seg.source.column;
        for (int i = 0; i < 6; ++i) {
          const double ratio = std::abs(q[i] - seed[i]) / (robot.joints()[i].max_velocity * cycle);
          if (ratio > t.worst_joint_step_ratio) t.worst_joint_step_ratio = ratio, t.worst_joint_line = seg.source.line;
        }
        t.worst_speed_ratio = std::max(t.worst_speed_ratio, p.path.path.v / *b.modal.vel_cp_mm_s);
        t.worst_ori_ratio = std::max(t.worst_ori_ratio, p.orientation.angularDistance(previous) / cycle / w_max);
        previous = p.orientation;
        if (b.modal.orientation == planner::OrientationMode::x_tangent_pose)
          t.worst_x_tangent = std::max(t.worst_x_tangent, (p.orientation * Eigen::Vector3d::UnitX() - p.path.tangent).norm());
        if (b.modal.orientation == planner::OrientationMode::full_pose) {
          const double theta = seg.start_orientation.angularDistance(seg.target_orientation);
          t.worst_full_pose_angle = std::max(
              t.worst_full_pose_angle,
              std::abs(p.orientation.angularDistance(seg.start_orientation) - theta * p.path.path.s / table.length()));
        }
      }
      // Every motion ends on its target point; modes that reach the target orientation end on it.
      t.worst_end_position = std::max(t.worst_end_position, (p.path.point - seg.curve->point(seg.curve->u_end())).norm());
      const auto mode = b.modal.orientation;
      if (mode == planner::OrientationMode::z_pose || mode == planner::OrientationMode::full_pose)
        t.worst_end_orientation = std::max(t.worst_end_orientation, p.orientation.angularDistance(seg.target_orientation));
      if (mode == planner::OrientationMode::z_pose_no_spin)
        t.worst_end_orientation = std::max(t.worst_end_orientation, (p.orientation * Eigen::Vector3d::UnitZ() -
                                                                     seg.target_orientation * Eigen::Vector3d::UnitZ()).norm());
      tool.translation() = p.path.point;
      tool.linear() = (p.orientation * Eigen::AngleAxisd(-pi / 2, Eigen::Vector3d::UnitY())).toRotationMatrix();
      ++t.motions;
    }
  }
  std::cout << "KR6 KRL run: " << t.motions << " motions, " << t.cycles << " cycles; speed/limit " << t.worst_speed_ratio
            << ", orientation speed/limit " << t.worst_ori_ratio << ", joint step/limit " << t.worst_joint_step_ratio << " (line " << t.worst_joint_line << ")"
            << ", X off tangent " << t.worst_x_tangent << ", FULL_POSE angle error " << t.worst_full_pose_angle << "\n";
  EXPECT_EQ(waits, 1);
  EXPECT_EQ(t.motions, 9) << "LIN, CIRC, SPL run, SLIN, SCIRC, NURBS, three LIN";
  EXPECT_LE(t.worst_speed_ratio, 1 + 1e-12);
  EXPECT_LE(t.worst_ori_ratio, 1 + 1e-6);
  EXPECT_LT(t.worst_joint_step_ratio, 1.0) << "no joint steps faster than its URDF speed: continuous";
  EXPECT_LT(t.worst_x_tangent, 1e-9);
  EXPECT_LT(t.worst_full_pose_angle, 1e-9);
  EXPECT_LT(t.worst_end_position, 1e-9);
  EXPECT_LT(t.worst_end_orientation, 1e-9);
}

}  // namespace
}  // namespace nurbsd::interp::krl
