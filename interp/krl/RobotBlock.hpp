#pragma once
// What the KRL interpreter hands to the planner: typed robot motions in program order, plain data like
// interp/MotionBlock.hpp. Cartesian targets are frames in $BASE (KUKA X Y Z mm, A B C deg: see
// KukaFrame.hpp) for the tool frame $TOOL; the flange pose in the robot's base is
// modal.base * target * modal.tool^-1 (KUKA's flange frame: X out of the flange).

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <variant>
#include <vector>

#include "interp/SourceLocation.hpp"
#include "planner/orientation/OrientationMode.hpp"

namespace nurbsd::interp::krl {

struct RobotPose {
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  std::optional<int> status;  // S: which inverse-kinematics branch (shoulder, elbow, wrist bits)
  std::optional<int> turn;    // T: bit i set when axis i+1 is negative
};

struct JointTarget {  // AXIS / E6AXIS, degrees A1..A6
  std::array<double, 6> deg{};
};

struct PtpMove {  // all joints synchronised; speed from modal.vel_axis_pct
  std::variant<JointTarget, RobotPose> target;
};

struct LinMove {
  RobotPose target;
};

enum class CircType { base, path };  // $CIRC_TYPE: orientation referred to the base or the path

struct CircMove {  // from the current position through aux to target; CA: the angle actually turned
  RobotPose aux;
  RobotPose target;
  std::optional<double> angle_deg;
};

enum class SplineSegmentKind { spl, slin, scirc };

struct SplinePoint {
  SplineSegmentKind kind = SplineSegmentKind::spl;
  RobotPose target;
  std::optional<RobotPose> aux;      // SCIRC
  std::optional<double> angle_deg;   // SCIRC CA
  SourceLocation source;
};

// SPLINE ... ENDSPLINE. Runs of SPL points are an interpolating cubic (planner/geometry/InterpolatingSpline:
// centripetal, averaged knots) from the current position through them; SLIN/SCIRC are line and arc pieces.
struct SplineMove {
  std::vector<SplinePoint> points;
};

// The nurbsd extension NURBS ... ENDNURBS: an explicit rational B-spline of the tool point in $BASE,
// knots.size() == control_points.size() + degree + 1; the orientation goes to `target` (the last
// control pose's A B C; the start's when the last control pose gives none).
struct NurbsPoseMove {
  int degree = 3;
  std::vector<Eigen::Vector3d> control_points;
  std::vector<double> weights;
  std::vector<double> knots;
  std::optional<Eigen::Quaterniond> target_orientation;
};

struct WaitTime {  // WAIT SEC
  double seconds = 0.0;
};

using RobotPayload = std::variant<PtpMove, LinMove, CircMove, SplineMove, NurbsPoseMove, WaitTime>;

// The program's settings as they stood when the motion was read. Unset optionals: the machine's limit.
struct RobotModal {
  std::optional<double> vel_cp_mm_s;   // $VEL.CP (programmed in m/s)
  std::optional<double> acc_cp_mm_s2;  // $ACC.CP (m/s^2)
  std::optional<double> vel_ori1_deg_s;  // $VEL.ORI1: swivel
  std::optional<double> vel_ori2_deg_s;  // $VEL.ORI2: rotation
  std::optional<double> acc_ori1_deg_s2;  // $ACC.ORI1, $ACC.ORI2: of a turn on the spot
  std::optional<double> acc_ori2_deg_s2;
  std::array<double, 6> vel_axis_pct{100, 100, 100, 100, 100, 100};  // $VEL_AXIS[1..6]
  std::array<double, 6> acc_axis_pct{100, 100, 100, 100, 100, 100};  // $ACC_AXIS[1..6]
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // $TOOL
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // $BASE
  planner::OrientationMode orientation = planner::OrientationMode::full_pose;  // $ORI_TYPE (#VAR)
  CircType circ_type = CircType::base;
  bool approximated = false;  // C_DIS on this motion: blend into the next within apo_cdis_mm
  double apo_cdis_mm = 0.0;   // $APO.CDIS
};

struct RobotBlock {
  RobotPayload payload;
  SourceLocation source;  // the motion keyword
  RobotModal modal;
};

}  // namespace nurbsd::interp::krl
