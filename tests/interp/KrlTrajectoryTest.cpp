// A KRL program with every statement (machines/samples/kr6-every-statement.src), planned for the KR6 R900 through the whole planner (ProgramSource
// -> KrlPathSource -> PathPlanner lookahead -> PathInterpolator), as nurbs-plan and the daemon run it.
// Checked at every 1 ms cycle against the definitions, from the setpoints alone: each orientation
// mode (X_TANGENT_POSE: tool X on the curve's tangent; FULL_POSE: angle from the motion's first
// orientation linear in path length; Z_POSE / Z_POSE_NO_SPIN: Z tilted about the one normal, linearly;
// FIXED_ORIENT constant; $CIRC_TYPE #PATH: constant relative to the circle's frame), the orientation
// speed against $VEL.ORI, the path speed against $VEL.CP, the joints continuous, and PTP moves
// synchronised (every joint at the same fraction) within $VEL_AXIS / $ACC_AXIS of their limits.
// Bad programs: errors at file:line:col.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>

#include "interp/ProgramSource.hpp"
#include "interp/krl/KukaFrame.hpp"
#include "interp/krl/RobotPath.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "kinematics/KukaStatusTurn.hpp"
#include "kinematics/OpwKinematics.hpp"
#include "planner/geometry/QuinticBezier.hpp"
#include "planner/joints/SetpointJoints.hpp"
#include "planner/trajectory/Trajectory.hpp"

namespace nurbsd::interp::krl {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180;

std::string program() {
  std::ifstream in(std::string(NURBSD_SOURCE_DIR) + "/machines/samples/kr6-every-statement.src");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Robot {
  kinematics::MachineKinematics machine = machine::load_machine_kinematics(std::string(NURBSD_SOURCE_DIR) + "/machines/kr6r900.toml");
  planner::MotionLimits limits{1e-3, 0.01, 250.0, 1000.0, 20000.0, {}};  // machines/kr6r900.toml [path]
  InterpreterSettings settings;
  Eigen::Vector3d start{500, 0, 250};
  const kinematics::Kinematics& k() const { return *machine.kinematics; }
};

// The mode of each source line, read off the program text as a programmer would.
struct LineMode {
  planner::OrientationMode mode = planner::OrientationMode::full_pose;
  bool circ_path = false;
};
std::map<int, LineMode> modes_by_line(const std::string& text) {
  std::map<int, LineMode> out;
  LineMode now;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto has = [&](const char* s) { return line.find(s) != std::string::npos; };
    if (has("#Z_POSE_NO_SPIN")) now.mode = planner::OrientationMode::z_pose_no_spin;
    else if (has("#Z_POSE")) now.mode = planner::OrientationMode::z_pose;
    else if (has("#VAR") || has("#FULL_POSE")) now.mode = planner::OrientationMode::full_pose;
    else if (has("#CONSTANT") || has("#FIXED_ORIENT")) now.mode = planner::OrientationMode::fixed_orient;
    else if (has("#X_TANGENT_POSE")) now.mode = planner::OrientationMode::x_tangent_pose;
    if (has("$CIRC_TYPE")) now.circ_path = has("#PATH");
    out[n] = now;
  }
  return out;
}

struct Row {
  double t = 0, v = 0, fraction = 0, omega = 0;
  std::size_t segment = 0;
  int line = 0;
  Eigen::Vector3d point, tangent, circle_axis = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  kinematics::JointVector q;
  bool joint = false;
  bool blend = false;  // a C_DIS blend: it turns from one motion's orientation to the next's, no mode's rule
  kinematics::JointVector joint_start, joint_target;
};

std::vector<Row> plan(const Robot& r, const std::string& text, const std::string& name) {
  std::istringstream in(text);
  ProgramSource source(in, name, {&r.settings, &r.machine, r.limits, {}}, r.start);
  planner::PathPlannerOptions options;
  options.limits = r.limits;
  planner::Trajectory trajectory(source, options, r.start);
  std::vector<Row> rows;
  kinematics::JointVector q = kinematics::JointVector::Zero(6), seed = q;
  planner::PathSetpoint sp;
  while (trajectory.next(sp)) {
    Row row;
    row.t = sp.t, row.v = sp.path.v, row.fraction = sp.fraction, row.omega = sp.angular_speed_rad_s;
    row.segment = sp.segment, row.line = sp.line;
    row.blend = dynamic_cast<const planner::QuinticBezier*>(sp.curve) != nullptr;
    seed = q;
    const kinematics::IkResult ik = planner::setpoint_joints(sp, r.k(), r.machine.tool_orientation, seed, q);
    if (!ik) throw std::runtime_error(kinematics::describe(ik, r.k()) + " at line " + std::to_string(sp.line));
    row.q = q;
    const Eigen::Isometry3d pose = planner::setpoint_pose(sp, r.k(), r.machine.tool_orientation, q);
    row.point = pose.translation();
    row.orientation = Eigen::Quaterniond(pose.linear());
    if (sp.joint_move) {
      row.joint = true;
      row.joint_start = sp.joint_move->start, row.joint_target = sp.joint_move->target;
    } else if (sp.curve) {
      const planner::CurveDerivatives d = sp.curve->derivatives(sp.u, 2);
      row.tangent = d.d1.normalized();
      const Eigen::Vector3d b = d.d1.cross(d.d2);
      if (b.norm() > 0) row.circle_axis = b.normalized();
    }
    rows.push_back(row);
  }
  return rows;
}

// The segments' rows: [begin, end) index ranges of consecutive rows of one segment.
std::vector<std::pair<std::size_t, std::size_t>> segments_of(const std::vector<Row>& rows) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (out.empty() || rows[i].segment != rows[out.back().first].segment) out.push_back({i, i});
    out.back().second = i + 1;
  }
  return out;
}

TEST(KrlTrajectory, EveryStatementThroughThePlannerKeepsTheModesAndLimits) {
  const Robot r;
  const std::string text = program();
  const std::vector<Row> rows = plan(r, text, "every_statement.src");
  ASSERT_GT(rows.size(), 1000u);
  const auto modes = modes_by_line(text);
  const auto joints = r.k().joints();
  const double dt = r.limits.cycle_s;
  const double w_max = 40 * deg, v_cp = 200.0;
  const std::array<double, 6> vel_share{0.5, 1, 0.8, 1, 1, 1}, acc_share{0.5, 1, 1, 1, 1, 1};

  double worst_v = 0, worst_omega = 0, worst_omega_fd = 0, worst_step = 0, worst_ptp_v = 0, worst_ptp_a = 0;
  double worst_sync = 0, worst_x = 0, worst_full = 0, worst_tilt = 0, worst_tilt_plane = 0, worst_fixed = 0, worst_path = 0;
  std::map<planner::OrientationMode, int> seen;
  int ptp_moves = 0, path_circles = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const Row &a = rows[i - 1], &b = rows[i];
    for (int j = 0; j < 6; ++j) {
      const double step = std::abs(b.q[j] - a.q[j]) / dt;
      const double vmax = joints[std::size_t(j)].max_velocity;
      if (b.joint) worst_ptp_v = std::max(worst_ptp_v, step / (vel_share[std::size_t(j)] * vmax));
      else worst_step = std::max(worst_step, step / vmax);
      if (i >= 2 && b.joint && a.joint && rows[i - 2].joint && a.segment == b.segment) {
        const double acc = std::abs(b.q[j] - 2 * a.q[j] + rows[i - 2].q[j]) / (dt * dt);
        worst_ptp_a = std::max(worst_ptp_a, acc / (acc_share[std::size_t(j)] * joints[std::size_t(j)].max_accel));
      }
    }
    if (!b.joint && !a.joint) {
      worst_v = std::max(worst_v, b.v / v_cp);
      worst_omega = std::max(worst_omega, b.omega / w_max);
      worst_omega_fd = std::max(worst_omega_fd, b.orientation.angularDistance(a.orientation) / dt / w_max);
    }
  }
  for (const auto& [begin, end] : segments_of(rows)) {
    const Row& first = rows[begin];
    const Row& last = rows[end - 1];
    if (first.joint) {
      ++ptp_moves;
      for (std::size_t i = begin; i < end; ++i)
        for (int j = 0; j < 6; ++j) {
          const double d = rows[i].joint_target[j] - rows[i].joint_start[j];
          if (std::abs(d) > 1e-6) worst_sync = std::max(worst_sync, std::abs((rows[i].q[j] - rows[i].joint_start[j]) / d - rows[i].fraction));
        }
      continue;
    }
    if (end - begin < 3 || first.blend) continue;
    const LineMode m = modes.at(first.line);
    ++seen[m.mode];
    const double span = last.fraction - first.fraction;
    const Eigen::Vector3d z0 = first.orientation * Eigen::Vector3d::UnitZ(), z1 = last.orientation * Eigen::Vector3d::UnitZ();
    const auto angle = [](const Eigen::Vector3d& u, const Eigen::Vector3d& w) { return std::atan2(u.cross(w).norm(), u.dot(w)); };
    const double tilt = angle(z0, z1);
    const double turn = first.orientation.angularDistance(last.orientation);
    for (std::size_t i = begin; i < end; ++i) {
      const Row& x = rows[i];
      const double f = span > 0 ? (x.fraction - first.fraction) / span : 0;
      const Eigen::Vector3d z = x.orientation * Eigen::Vector3d::UnitZ();
      if (m.circ_path && first.circle_axis.norm() > 0 && m.mode == planner::OrientationMode::fixed_orient) {
        // Constant relative to the circle's frame (tangent, axis x tangent, axis).
        const auto frame = [](const Row& y) {
          Eigen::Matrix3d f3;
          f3 << y.tangent, y.circle_axis.cross(y.tangent), y.circle_axis;
          return f3;
        };
        worst_path = std::max(worst_path, (frame(x).transpose() * x.orientation.toRotationMatrix() -
                                           frame(first).transpose() * first.orientation.toRotationMatrix()).norm());
        continue;
      }
      switch (m.mode) {
        case planner::OrientationMode::x_tangent_pose:
          worst_x = std::max(worst_x, (x.orientation * Eigen::Vector3d::UnitX() - x.tangent).norm());
          break;
        case planner::OrientationMode::full_pose:
          worst_full = std::max(worst_full, std::abs(x.orientation.angularDistance(first.orientation) - turn * f));
          break;
        case planner::OrientationMode::z_pose:
        case planner::OrientationMode::z_pose_no_spin: {
          worst_tilt = std::max(worst_tilt, std::abs(angle(z, z0) - tilt * f));
          if (tilt > 1e-6) worst_tilt_plane = std::max(worst_tilt_plane, std::abs(z.dot(z0.cross(z1).normalized())));
          if (m.mode == planner::OrientationMode::z_pose_no_spin)  // no spin: the whole turn is the tilt
            worst_full = std::max(worst_full, std::abs(x.orientation.angularDistance(first.orientation) - tilt * f));
          break;
        }
        case planner::OrientationMode::fixed_orient:
          worst_fixed = std::max(worst_fixed, x.orientation.angularDistance(first.orientation));
          break;
      }
    }
    if (m.circ_path) ++path_circles;
  }
  std::cout << "KR6 KRL through the planner: " << rows.size() << " cycles, " << ptp_moves << " PTP; speed/$VEL.CP "
            << worst_v << ", omega/$VEL.ORI " << worst_omega << " (finite differences " << worst_omega_fd
            << "), PTP joint speed/share " << worst_ptp_v << ", accel/share " << worst_ptp_a << ", PTP sync " << worst_sync
            << ", Cartesian joint step/limit " << worst_step << ", X off tangent " << worst_x << ", FULL_POSE / NO_SPIN angle "
            << worst_full << ", Z tilt " << worst_tilt << " (off plane " << worst_tilt_plane << "), FIXED " << worst_fixed
            << ", #PATH " << worst_path << "\n";
  // C_DIS rounds the corner after its motion (a blend segment reporting that motion's line); the other
  // motions end at rest or join tangentially.
  std::vector<std::string> lines{""};
  for (std::istringstream in(text); std::getline(in, lines.emplace_back());) {
  }
  int blend_rows = 0;
  for (const Row& x : rows) {
    if (!x.blend) continue;
    ++blend_rows;
    EXPECT_NE(lines.at(static_cast<std::size_t>(x.line)).find("C_DIS"), std::string::npos) << "line " << x.line;
  }
  EXPECT_GT(blend_rows, 0);
  EXPECT_EQ(ptp_moves, 4) << "home, side, start (S/T), home";
  EXPECT_EQ(path_circles, 1);
  for (auto mode : {planner::OrientationMode::x_tangent_pose, planner::OrientationMode::full_pose, planner::OrientationMode::z_pose,
                    planner::OrientationMode::z_pose_no_spin, planner::OrientationMode::fixed_orient})
    EXPECT_GE(seen[mode], 1) << planner::to_string(mode);
  EXPECT_LE(worst_v, 1 + 1e-9);
  EXPECT_LE(worst_omega, 1 + 1e-9);
  EXPECT_LE(worst_omega_fd, 1 + 1e-3);
  EXPECT_LE(worst_ptp_v, 1 + 1e-6);
  EXPECT_LE(worst_ptp_a, 1 + 1e-3);
  EXPECT_LT(worst_sync, 1e-12);
  EXPECT_LT(worst_step, 1.0) << "no joint steps faster than its URDF speed: continuous";
  EXPECT_LT(worst_x, 1e-9);
  EXPECT_LT(worst_full, 1e-9);
  EXPECT_LT(worst_tilt, 1e-9);
  EXPECT_LT(worst_tilt_plane, 1e-9);
  EXPECT_LT(worst_fixed, 1e-12);
  EXPECT_LT(worst_path, 1e-9);
}

TEST(KrlTrajectory, PathItemsCarryTheProgramsSettings) {
  const Robot r;
  std::istringstream in(
      "DEF t()\n$BASE = {X 500, Y 0, Z 250, A 0, B 0, C 0}\nPTP {X 0, Y 0, Z 0, A 0, B 90, C 0}\n$VEL.CP = 0.05\n"
      "$VEL.ORI1 = 30\n$VEL.ORI2 = 20\n$APO.CDIS = 0.8\nLIN {X 20} C_DIS\nLIN {X 25} C_DIS\nWAIT SEC 0.5\n"
      "SPLINE\n  SPL {X 30, Y 10}\n  SPL {X 40, Y 0}\n  SLIN {X 50}\nENDSPLINE C_DIS\nLIN {X 60} C_DIS\n"
      "LIN {X 70} C_DIS\nPTP {X 0, Y 0, Z 0, A 0, B 90, C 0}\nLIN {X 10} C_DIS\nEND\n");
  ProgramSource source(in, "items.src", {&r.settings, &r.machine, r.limits, {}}, r.start);
  std::vector<planner::PathItem> items;
  while (auto item = source.next()) items.push_back(std::move(*item));
  ASSERT_EQ(items.size(), 9u) << "the first PTP, to where the robot stands, is no motion";
  EXPECT_DOUBLE_EQ(items[0].feed_mm_s, 50.0);
  EXPECT_DOUBLE_EQ(items[0].max_orientation_speed_rad_s, 20 * deg) << "the smaller of $VEL.ORI1 and 2";
  EXPECT_EQ(items[0].offset_mm, Eigen::Vector3d(500, 0, 250));
  EXPECT_LT((items[0].curve->point(items[0].curve->u_end()) - Eigen::Vector3d(520, 0, 250)).norm(), 1e-9) << "in the robot's base";
  ASSERT_NE(items[0].orientation, nullptr);
  // C_DIS blends within $APO.CDIS into a Cartesian motion; before a WAIT, a PTP or END it ends at rest.
  // LIN, LIN before WAIT, WAIT, SPL run, SLIN (ENDSPLINE C_DIS), LIN, LIN before PTP, PTP, LIN at END.
  const std::vector<double> blend{0.8, 0.0, 0.0, 0.0, 0.8, 0.8, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < items.size(); ++i) EXPECT_DOUBLE_EQ(items[i].blend_tolerance_mm, blend[i]) << "item " << i;
  EXPECT_FALSE(items[2].curve);
  EXPECT_DOUBLE_EQ(items[2].stop_s, 0.5);
  EXPECT_TRUE(items[7].joint_move) << "the PTP back";
  for (std::size_t i : {0, 1, 3, 4, 5, 6, 8}) EXPECT_FALSE(items[i].joint_move) << i;
}

TEST(KrlTrajectory, CartesianPtpReachesItsTargetOnTheStatusAndTurnBranch) {
  const Robot r;
  const auto rows = plan(r, "DEF t()\n$BASE = {X 450, Y 0, Z 250, A 0, B 0, C 0}\n"
                            "PTP {X 0, Y 0, Z 0, A 175, B 60, C 170, S 'B010', T 'B001010'}\nEND\n", "ptp.src");
  ASSERT_FALSE(rows.empty());
  const kinematics::JointVector q = rows.back().q;
  const kinematics::KukaStatusTurn st(dynamic_cast<const kinematics::OpwKinematics&>(r.k()));
  EXPECT_EQ(st.status(q), 2);
  EXPECT_EQ(kinematics::KukaStatusTurn::turn(q), 10);
  const Eigen::Isometry3d target = Eigen::Translation3d(450, 0, 250) * frame_from_xyzabc(0, 0, 0, 175, 60, 170);
  const Eigen::Isometry3d got = r.k().forward(q);
  EXPECT_LT((got.translation() - target.translation()).norm(), 1e-9);
  EXPECT_LT((got.linear() - kuka_tool_z_frame(target.linear()).toRotationMatrix()).norm(), 1e-9);
}

std::string error_of(const std::string& body, const std::string& name = "bad.src") {
  const Robot r;
  try {
    plan(r, "DEF bad()\n" + body + "END\n", name);
  } catch (const ProgramError& e) {
    return e.what();
  }
  return "no error";
}

TEST(KrlTrajectory, BadProgramsSayFileLineColumn) {
  EXPECT_EQ(error_of("$VEL.CP = 0.1\n$ACC.CP = 0.5\n  LIN {X 500, Y 0, Z 240, A 0, B 90, C 0}\n"),
            "bad.src:4:3: error: LIN: $ACC.CP = 0.5 m/s^2 is below the machine's path acceleration 1 m/s^2; the lookahead "
            "plans with one path acceleration, a lower one per motion is not supported yet");
  EXPECT_EQ(error_of("$TOOL = {X 0, Y 0, Z 100, A 0, B 0, C 0}\n$VEL.CP = 0.1\nLIN {X 500, Y 0, Z 240, A 0, B 90, C 0}\n"),
            "bad.src:4:1: error: LIN: $TOOL must be $NULLFRAME: the tool is the machine file's ([kinematics] tool_xyz_mm, "
            "tool_rpy_deg); a program's own $TOOL is not supported yet");
  EXPECT_EQ(error_of("$APO.CDIS = 2\n PTP {A1 10, A2 -90, A3 90, A4 0, A5 45, A6 0} C_DIS\n"),
            "bad.src:3:2: error: PTP: C_DIS is not supported on PTP: joint moves run rest to rest");
  EXPECT_EQ(error_of("PTP {A1 0, A2 -90, A3 170, A4 0, A5 45, A6 0}\n"),
            "bad.src:2:1: error: PTP: A3 = 170 deg is outside joint 'joint_a3' travel [-120, 156] deg");
  EXPECT_EQ(error_of("PTP {X 3000, Y 0, Z 0, A 0, B 90, C 0}\n").substr(0, 54),
            "bad.src:2:1: error: PTP: the robot cannot reach the ta");
  EXPECT_EQ(error_of("$VEL.CP = 0.1\nLIN {X 2500, Y 0, Z 250, A 0, B 90, C 0}\n").substr(0, 44),
            "bad.src:3:1: error: the robot cannot reach (");
  EXPECT_EQ(error_of("$VEL.CP = 0.1\nLIN {X 500, Y 0, Z 250, A 90, B 90, C 0}\n"),
            "bad.src:3:1: error: LIN: the tool turns without the tool point moving; a turn on the spot is a PTP");
}

TEST(KrlTrajectory, KrlOnAGantryIsRefused) {
  const kinematics::MachineKinematics gantry = machine::load_machine_kinematics(std::string(NURBSD_SOURCE_DIR) + "/machines/gantry-xyz.toml");
  const InterpreterSettings settings;
  std::istringstream in("DEF t()\nEND\n");
  try {
    ProgramSource source(in, "job.SRC", {&settings, &gantry, {}, {}}, Eigen::Vector3d::Zero());
    FAIL() << "a KRL program was accepted on a gantry";
  } catch (const ProgramError& e) {
    EXPECT_STREQ(e.what(), "job.SRC:1:1: error: a KRL program (.src) runs on a 6R robot; machine 'gantry-xyz' is a gantry_xyz");
  }
}

}  // namespace
}  // namespace nurbsd::interp::krl
