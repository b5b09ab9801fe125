#include "interp/krl/KrlPathSource.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "interp/krl/RobotPath.hpp"
#include "kinematics/KukaStatusTurn.hpp"
#include "kinematics/OpwKinematics.hpp"
#include "planner/geometry/CircularArc.hpp"
#include "planner/arclength/ExactParameterSolver.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/orientation/PathRelativeOrientation.hpp"
#include "planner/trajectory/TurnOnSpot.hpp"

namespace nurbsd::interp::krl {

namespace {

constexpr double deg = std::numbers::pi / 180.0;
// Joint moves shorter than this on every joint are no motion (rad / mm).
constexpr double min_joint_step = 1e-9;
// Cartesian moves shorter than this with no turn are skipped, like G-code's zero-length moves (mm).
constexpr double min_length_mm = 1e-9;
// The inverse kinematics follows a Cartesian motion before it is planned at one sample per mm of path
// and per degree of tool turn (at least two, at most max_samples).
constexpr double sample_mm = 1.0;
constexpr double sample_rad = deg;
constexpr int max_samples = 4096;

// Z-forward tool frame (the kinematics' tool) <-> KUKA's tool axes (X forward).
const Eigen::Matrix3d kuka_from_tool_z = Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();

Eigen::Isometry3d kinematics_pose(const Eigen::Vector3d& point, const Eigen::Quaterniond& tool_z) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = tool_z.toRotationMatrix();
  pose.translation() = point;
  return pose;
}

// The block with every pose in the robot's base: base * pose (positions, orientations, NURBS points).
RobotBlock in_robot_base(const RobotBlock& block) {
  RobotBlock b = block;
  const Eigen::Isometry3d& base = block.modal.base;
  const auto move = [&](RobotPose& p) { p.frame = base * p.frame; };
  std::visit(
      [&](auto& m) {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, LinMove>) {
          move(m.target);
        } else if constexpr (std::is_same_v<M, CircMove>) {
          move(m.aux), move(m.target);
        } else if constexpr (std::is_same_v<M, SplineMove>) {
          for (SplinePoint& p : m.points) {
            move(p.target);
            if (p.aux) move(*p.aux);
          }
        } else if constexpr (std::is_same_v<M, NurbsPoseMove>) {
          for (Eigen::Vector3d& c : m.control_points) c = base * c;
          if (m.target_orientation) m.target_orientation = Eigen::Quaterniond(base.linear() * m.target_orientation->toRotationMatrix());
        }
      },
      b.payload);
  return b;
}

const char* motion_name(const RobotPayload& p) {
  if (std::holds_alternative<PtpMove>(p)) return "PTP";
  if (std::holds_alternative<LinMove>(p)) return "LIN";
  if (std::holds_alternative<CircMove>(p)) return "CIRC";
  if (std::holds_alternative<SplineMove>(p)) return "SPLINE";
  if (std::holds_alternative<NurbsPoseMove>(p)) return "NURBS";
  return "WAIT";
}

}  // namespace

KrlPathSource::KrlPathSource(KrlInterpreter& interpreter, const KrlRobot& robot)
    : interpreter_(&interpreter), robot_(robot), joints_(robot.start_joints) {
  if (!robot_.kinematics || robot_.kinematics->cartesian_dof() != 6 || robot_.kinematics->joint_count() != 6)
    throw std::invalid_argument("KRL programs run on a 6-joint robot (kind serial_6r)");
  if (joints_.size() != 6) throw std::invalid_argument("KRL: the robot's start needs its 6 joint values");
  tool_ = robot_.kinematics->forward(joints_);
  tool_.linear() = tool_.linear() * kuka_from_tool_z;
}

std::optional<planner::PathItem> KrlPathSource::next() {
  // One block ahead: whether a motion's C_DIS can blend depends on what follows it.
  while (ready_.size() < 2 && !ended_) {
    std::optional<RobotBlock> block = interpreter_->next_block();
    if (!block) {
      ended_ = true;
      if (!ready_.empty()) ready_.back().blend_tolerance_mm = 0.0;  // nothing to blend into
      break;
    }
    ++blocks_;
    if (block->source.line < robot_.first_line) continue;
    // A PTP or a WAIT starts from rest (KRL too stops there: no CP-PTP approximation here).
    if (!ready_.empty() && !std::holds_alternative<LinMove>(block->payload) &&
        !std::holds_alternative<CircMove>(block->payload) && !std::holds_alternative<SplineMove>(block->payload) &&
        !std::holds_alternative<NurbsPoseMove>(block->payload))
      ready_.back().blend_tolerance_mm = 0.0;
    read(*block);
  }
  if (ready_.empty()) return std::nullopt;
  planner::PathItem item = std::move(ready_.front());
  ready_.pop_front();
  if (item.curve) ++moves_;
  return item;
}

void KrlPathSource::read(const RobotBlock& block) {
  if (const auto* wait = std::get_if<WaitTime>(&block.payload)) {
    last_blends_ = false;
    planner::PathItem stop;
    stop.stop_s = wait->seconds;
    stop.line = block.source.line;
    ready_.push_back(std::move(stop));
    return;
  }
  if (!block.modal.tool.isApprox(Eigen::Isometry3d::Identity(), 1e-12))
    throw ProgramError(block.source, fmt::format("{}: $TOOL must be $NULLFRAME: the tool is the machine file's "
                                                 "([kinematics] tool_xyz_mm, tool_rpy_deg); a program's own $TOOL is not supported yet",
                                                 motion_name(block.payload)));
  if (const auto* ptp = std::get_if<PtpMove>(&block.payload)) return joint_move(block, *ptp);
  cartesian(block);
}

void KrlPathSource::joint_move(const RobotBlock& block, const PtpMove& ptp) {
  if (block.modal.approximated)
    throw ProgramError(block.source, "PTP: C_DIS is not supported on PTP: joint moves run rest to rest");
  const kinematics::Kinematics& k = *robot_.kinematics;
  const auto limits = k.joints();
  kinematics::JointVector target(6);
  if (const auto* axes = std::get_if<JointTarget>(&ptp.target)) {
    for (int i = 0; i < 6; ++i) target[i] = kinematics::from_user_units(limits[std::size_t(i)], axes->deg[std::size_t(i)]);
    if (const int j = k.first_joint_outside_travel(target); j >= 0) {
      const kinematics::JointLimit& l = limits[std::size_t(j)];
      throw ProgramError(block.source, fmt::format("PTP: A{} = {:g} {} is outside joint '{}' travel [{:g}, {:g}] {}", j + 1,
                                                   axes->deg[std::size_t(j)], kinematics::user_unit(l), l.name,
                                                   kinematics::to_user_units(l, l.min), kinematics::to_user_units(l, l.max), kinematics::user_unit(l)));
    }
  } else {
    const RobotPose& pose = std::get<RobotPose>(ptp.target);
    const Eigen::Isometry3d in_base = block.modal.base * pose.frame;
    const Eigen::Isometry3d goal = kinematics_pose(in_base.translation(), kuka_tool_z_frame(in_base.linear()));
    kinematics::IkResult r;
    if (pose.status) {
      const auto* opw = dynamic_cast<const kinematics::OpwKinematics*>(&k);
      if (!opw) throw ProgramError(block.source, "PTP: S (Status) needs an OPW robot (solver = \"opw\")");
      r = kinematics::KukaStatusTurn(*opw).inverse(goal, *pose.status, pose.turn, joints_, target);
    } else {
      r = k.inverse(goal, joints_, target);
    }
    if (!r) throw ProgramError(block.source, "PTP: the robot cannot reach the target: " + kinematics::describe(r, k));
  }
  last_blends_ = false;
  planner::JointMove move{joints_, target};
  if (move.largest_step() < min_joint_step) return;
  planner::JointMoveInput in;
  in.joints = limits;
  for (std::size_t i = 0; i < 6; ++i) {
    in.velocity_share[i] = block.modal.vel_axis_pct[i] / 100.0;
    in.accel_share[i] = block.modal.acc_axis_pct[i] / 100.0;
  }
  in.path = robot_.limits;
  double length = 0.0;
  try {
    length = planner::joint_move_length(move, in);
  } catch (const std::invalid_argument& e) {
    throw ProgramError(block.source, std::string("PTP: ") + e.what());
  }
  planner::PathItem item;
  const Eigen::Vector3d from = tool_.translation();
  item.curve = std::make_unique<planner::Line>(from, from + Eigen::Vector3d(length, 0, 0));
  item.table = std::make_unique<planner::ArcLengthTable>(*item.curve);
  item.joint_move = std::make_unique<planner::JointMove>(move);
  item.exact_stop = true;
  item.line = block.source.line;
  item.offset_mm = block.modal.base.translation();
  ready_.push_back(std::move(item));
  joints_ = target;
  tool_ = k.forward(joints_);
  tool_.linear() = tool_.linear() * kuka_from_tool_z;
}

void KrlPathSource::cartesian(const RobotBlock& block) {
  const RobotModal& m = block.modal;
  const char* name = motion_name(block.payload);
  if (m.acc_cp_mm_s2 && *m.acc_cp_mm_s2 < robot_.limits.max_accel_mm_s2)
    throw ProgramError(block.source,
                       fmt::format("{}: $ACC.CP = {:g} m/s^2 is below the machine's path acceleration {:g} m/s^2; the "
                                   "lookahead plans with one path acceleration, a lower one per motion is not supported yet",
                                   name, *m.acc_cp_mm_s2 / 1000.0, robot_.limits.max_accel_mm_s2 / 1000.0));
  if (!m.vel_cp_mm_s) throw ProgramError(block.source, fmt::format("{}: $VEL.CP is not set", name));
  double ori_limit = std::numeric_limits<double>::infinity();
  if (m.vel_ori1_deg_s) ori_limit = std::min(ori_limit, *m.vel_ori1_deg_s * deg);
  if (m.vel_ori2_deg_s) ori_limit = std::min(ori_limit, *m.vel_ori2_deg_s * deg);

  std::vector<RobotSegment> segments = robot_segments(in_robot_base(block), tool_);
  const std::size_t first = ready_.size();
  for (RobotSegment& seg : segments) {
    // Each piece starts from where the tool is: under FIXED_ORIENT or Z_POSE_NO_SPIN that is not the
    // orientation the previous piece was programmed to.
    seg.start_orientation = kuka_tool_z_frame(tool_.linear());
    planner::PathItem item;
    if (seg.curve) item.table = std::make_unique<planner::ArcLengthTable>(*seg.curve);
    const double length = item.table ? item.table->length() : 0.0;
    if (length < min_length_mm) {
      // The tool point stays; under FIXED_ORIENT so does the orientation.
      if (m.orientation != planner::OrientationMode::fixed_orient) turn(seg.target_orientation, m, seg.source, name);
      continue;
    }
    planner::RotationalInterpolationInput in;
    in.mode = m.orientation;
    in.start = seg.start_orientation;
    in.target = seg.target_orientation;
    in.path_length_mm = length;
    // X_TANGENT_POSE: Z stays normal to the surface the motion starts on (its start Z).
    in.reference = {planner::TangentReference::Kind::surface_normal, seg.start_orientation * Eigen::Vector3d::UnitZ()};
    const bool on_circle = dynamic_cast<const planner::CircularArc*>(seg.curve.get()) != nullptr;
    try {
      if (m.circ_type == CircType::path && on_circle && m.orientation != planner::OrientationMode::x_tangent_pose)
        item.orientation = planner::make_path_relative_orientation(in, *seg.curve);
      else
        item.orientation = planner::make_rotational_interpolation(in, *seg.curve);
    } catch (const std::invalid_argument& e) {
      throw ProgramError(seg.source, fmt::format("{}: {}", name, e.what()));
    }
    // The motion's own start is not where the tool points (X_TANGENT_POSE: X onto the tangent): turn
    // there first, unless the motion before blends into this one (its blend turns the tool).
    if (!last_blends_)
      turn(item.orientation->orientation(0.0, seg.curve->derivatives(seg.curve->u_begin(), 3)), m, seg.source, name);
    item.curve = std::move(seg.curve);
    item.feed_mm_s = *m.vel_cp_mm_s;
    item.max_orientation_speed_rad_s = ori_limit;
    item.blend_tolerance_mm = m.approximated ? m.apo_cdis_mm : 0.0;
    item.line = seg.source.line;
    item.offset_mm = m.base.translation();
    follow(item, seg.source);
    last_blends_ = item.blend_tolerance_mm > 0.0;
    ready_.push_back(std::move(item));
  }
  // Inside a SPLINE the segments flow into each other; only the block's last may be blended.
  for (std::size_t i = first; i + 1 < ready_.size(); ++i) ready_[i].blend_tolerance_mm = 0.0;
}

void KrlPathSource::turn(const Eigen::Quaterniond& to, const RobotModal& m, const SourceLocation& at, const char* name) {
  const Eigen::Quaterniond from = kuka_tool_z_frame(tool_.linear());
  if (from.angularDistance(to) < planner::kMinTurnRad) return;
  planner::TurnOnSpotInput in;
  in.point = tool_.translation();
  in.from = from;
  in.to = to;
  in.max_speed_rad_s = std::numeric_limits<double>::infinity();
  if (m.vel_ori1_deg_s) in.max_speed_rad_s = std::min(in.max_speed_rad_s, *m.vel_ori1_deg_s * deg);
  if (m.vel_ori2_deg_s) in.max_speed_rad_s = std::min(in.max_speed_rad_s, *m.vel_ori2_deg_s * deg);
  in.max_accel_rad_s2 = robot_.limits.max_orientation_accel_rad_s2;
  if (m.acc_ori1_deg_s2) in.max_accel_rad_s2 = std::min(in.max_accel_rad_s2, *m.acc_ori1_deg_s2 * deg);
  if (m.acc_ori2_deg_s2) in.max_accel_rad_s2 = std::min(in.max_accel_rad_s2, *m.acc_ori2_deg_s2 * deg);
  in.path = robot_.limits;
  in.line = at.line;
  planner::PathItem item;
  try {
    item = planner::make_turn_on_spot(in);
  } catch (const std::invalid_argument& e) {
    throw ProgramError(at, fmt::format("{}: the tool turns {:.3f} deg on the spot, and {}", name,
                                       from.angularDistance(to) / deg, e.what()));
  }
  item.offset_mm = m.base.translation();
  if (!ready_.empty()) ready_.back().blend_tolerance_mm = 0.0;  // nothing blends into a turn: it starts at rest
  follow(item, at);
  last_blends_ = false;
  ready_.push_back(std::move(item));
}

void KrlPathSource::follow(const planner::PathItem& item, const SourceLocation& at) {
  const kinematics::Kinematics& k = *robot_.kinematics;
  const planner::ArcLengthTable& table = *item.table;
  const planner::ExactParameterSolver u_of(table);
  const planner::CurveDerivatives d0 = item.curve->derivatives(item.curve->u_begin(), 3);
  const planner::CurveDerivatives d1 = item.curve->derivatives(item.curve->u_end(), 3);
  const double turn = item.orientation->orientation(0.0, d0).angularDistance(item.orientation->orientation(1.0, d1));
  const double wanted = std::max(table.length() / sample_mm, turn / sample_rad);
  const int n = static_cast<int>(std::clamp(std::ceil(wanted), 2.0, double(max_samples)));
  kinematics::JointVector q(6);
  planner::CurveDerivatives d;
  for (int i = 1; i <= n; ++i) {
    const double s = table.length() * i / n;
    d = item.curve->derivatives(u_of.solve(s), 3);
    if (item.turn_on_spot) d.point = item.curve->point(item.curve->u_begin());
    const Eigen::Quaterniond o = item.orientation->orientation(static_cast<double>(i) / n, d);
    if (const kinematics::IkResult r = k.inverse(kinematics_pose(d.point, o), joints_, q); !r)
      throw ProgramError(at, fmt::format("the robot cannot reach ({:.3f}, {:.3f}, {:.3f}) mm in its base: {}", d.point.x(),
                                         d.point.y(), d.point.z(), kinematics::describe(r, k)));
    joints_ = q;
    if (i == n) {
      tool_.translation() = d.point;
      tool_.linear() = o.toRotationMatrix() * kuka_from_tool_z;
    }
  }
}

}  // namespace nurbsd::interp::krl
