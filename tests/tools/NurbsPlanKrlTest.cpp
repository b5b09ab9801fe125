// nurbs-plan on KRL programs (.src) as a user runs it on the KR6: the same G06.2 curve as G-code and as
// the KRL NURBS extension gives the same CSV rows; KRL on a gantry and bad programs are refused with
// file:line:col; a PTP's rows are synchronised joints; the every-statement sample keeps its limits.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <iostream>

#include "MachineFile.hpp"
#include "RunNurbsPlan.hpp"

namespace nurbsd::test {
namespace {

using Rows = std::vector<std::vector<double>>;

Rows read_rows(const std::string& csv, std::string* header = nullptr) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  if (header) *header = line;
  Rows rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) v.push_back(std::stod(cell));
    rows.push_back(std::move(v));
  }
  return rows;
}

Rows plan_rows(const std::string& name, const std::string& text, std::string* header = nullptr) {
  const auto dir = temp_dir("krl-plan");
  const std::string program = write_file(dir / name, text), csv = (dir / (name + ".csv")).string();
  const RunResult r = run_nurbs_plan(program + " --machine " + NURBSD_KR6_TOML + " --csv " + csv);
  EXPECT_EQ(r.status, 0) << r.out;
  return read_rows(csv, header);
}

TEST(NurbsPlanKrl, G062AndTheKrlNurbsGiveTheSameRows) {
  // The KR6's G-code start: G54 = (500, 0, 250), tool Z down; the KRL program starts where the robot
  // stands (the PTP to there is no motion), in a $BASE on G54, with the orientation kept (#CONSTANT).
  const Rows gcode = plan_rows("same.ngc",
                               "G21 G90 G17 F6000\nG06.2 P4 K0 X0 Y0 Z0 R1\nK0 X10 Y0 R2\nK0 X10 Y10\nK0 X20 Y10 Z5\n"
                               "K1\nK1\nK1\nK1\nM2\n");
  const Rows krl = plan_rows("same.src",
                             "DEF same()\n  $BASE = {X 500, Y 0, Z 250, A 0, B 0, C 0}\n  PTP {X 0, Y 0, Z 0, A 0, B 90, C 0}\n"
                             "  $ORI_TYPE = #CONSTANT\n"
                             "  $VEL.CP = 0.1\n  NURBS DEGREE 3\n    NCP {X 0, Y 0, Z 0}\n    NCP {X 10, Y 0, Z 0} W 2\n"
                             "    NCP {X 10, Y 10, Z 0}\n    NCP {X 20, Y 10, Z 5}\n    KNOTS 0, 0, 0, 0, 1, 1, 1, 1\n"
                             "  ENDNURBS\nEND\n");
  ASSERT_EQ(gcode.size(), krl.size());
  ASSERT_GT(gcode.size(), 100u);
  double worst = 0, worst_q = 0;
  for (std::size_t i = 0; i < gcode.size(); ++i) {
    ASSERT_EQ(gcode[i].size(), 19u);
    ASSERT_EQ(krl[i].size(), 19u);
    for (std::size_t c = 0; c < 19; ++c) {
      if (c == 5) continue;  // the source line differs
      if (c >= 9 && c < 13) continue;
      worst = std::max(worst, std::abs(gcode[i][c] - krl[i][c]));
    }
    // The quaternion up to its sign.
    double dot = 0;
    for (std::size_t c = 9; c < 13; ++c) dot += gcode[i][c] * krl[i][c];
    worst_q = std::max(worst_q, 1 - std::abs(dot));
  }
  std::cout << "G06.2 vs KRL NURBS through nurbs-plan: " << gcode.size() << " rows, largest difference " << worst
            << " (t, mm, mm/s, deg), quaternion 1-|dot| " << worst_q << "\n";
  EXPECT_LE(worst, 2e-9) << "the CSV's last digit";
  EXPECT_LE(worst_q, 1e-9);
}

TEST(NurbsPlanKrl, PtpRowsAreSynchronisedJointsWithTheirPose) {
  std::string header;
  const Rows rows = plan_rows("ptp.src", "DEF p()\n  PTP {A1 30, A2 -80, A3 100, A4 20, A5 30, A6 -40}\nEND\n", &header);
  EXPECT_EQ(header, "t,x,y,z,feed,line,mx,my,mz,qw,qx,qy,qz,j1,j2,j3,j4,j5,j6");
  ASSERT_GT(rows.size(), 10u);
  const std::vector<double>& first = rows.front();
  const std::vector<double>& last = rows.back();
  const std::vector<double> target{30, -80, 100, 20, 30, -40};
  double worst = 0;
  for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(last[13 + j], target[j], 1e-9);
  for (const auto& r : rows) {
    // Every joint at the same fraction of its way (the CSV's 1e-9 deg digits apart).
    const double f = (r[13] - first[13]) / (last[13] - first[13]);
    for (std::size_t j = 1; j < 6; ++j)
      if (std::abs(last[13 + j] - first[13 + j]) > 1.0)
        worst = std::max(worst, std::abs((r[13 + j] - first[13 + j]) / (last[13 + j] - first[13 + j]) - f));
  }
  EXPECT_LT(worst, 1e-8);
  // The rows' pose follows the joints (forward kinematics), not a straight line: the tool point moves.
  EXPECT_GT(std::hypot(last[6] - first[6], last[7] - first[7], last[8] - first[8]), 10.0);
}

int line_of(const std::string& file, const std::string& statement, int nth = 1) {
  std::ifstream in(file);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(statement) != std::string::npos && --nth == 0) return n;
  return -1;
}

TEST(NurbsPlanKrl, EveryStatementSampleKeepsItsLimitsRowByRow) {
  // The in-process test (tests/interp/KrlTrajectoryTest.cpp) checks each mode to 1e-9 at full precision;
  // here the CSV a user gets, to its 1e-9 digits.
  const std::string file = std::string(NURBSD_SAMPLES_DIR) + "/kr6-every-statement.src";
  const auto dir = temp_dir("krl-every");
  const std::string csv = (dir / "every.csv").string();
  const RunResult r = run_nurbs_plan(file + " --machine " + NURBSD_KR6_TOML + " --csv " + csv);
  ASSERT_EQ(r.status, 0) << r.out;
  const Rows rows = read_rows(csv);
  ASSERT_GT(rows.size(), 5000u);
  const machine::MachineFile m = machine::load_machine_file(NURBSD_KR6_TOML);
  const auto joints = m.kinematics.kinematics->joints();
  const double dt = 1e-3, w_max = 40.0 * M_PI / 180, v_cp = 200.0;
  const std::vector<int> ptp{line_of(file, "PTP home"), line_of(file, "PTP side"), line_of(file, "PTP start"),
                             line_of(file, "PTP home", 2)};
  const int x_tangent = line_of(file, "LIN {X 0, Y 0, Z 0}");
  const std::array<double, 6> vel_share{0.5, 1, 0.8, 1, 1, 1};
  const auto is_ptp = [&](const std::vector<double>& row) { return std::find(ptp.begin(), ptp.end(), int(row[5])) != ptp.end(); };
  const auto quaternion = [](const std::vector<double>& row) { return Eigen::Quaterniond(row[9], row[10], row[11], row[12]); };
  double worst_joint = 0, worst_ptp = 0, worst_w = 0, worst_v = 0, worst_x = 0;
  int x_rows = 0, ptp_rows = 0;
  const Eigen::Vector3d line_direction = (Eigen::Vector3d(0, 0, 0) - Eigen::Vector3d(10, -50, 20)).normalized();
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto &a = rows[i - 1], &b = rows[i];
    const bool joint_move = is_ptp(b);
    ptp_rows += joint_move;
    for (std::size_t j = 0; j < 6; ++j) {
      const double rate = std::abs(b[13 + j] - a[13 + j]) * M_PI / 180 / dt / joints[j].max_velocity;
      if (joint_move) worst_ptp = std::max(worst_ptp, rate / vel_share[j]);
      else worst_joint = std::max(worst_joint, rate);
    }
    if (!joint_move && !is_ptp(a)) {
      worst_v = std::max(worst_v, b[4] / v_cp);
      worst_w = std::max(worst_w, quaternion(b).angularDistance(quaternion(a)) / dt / w_max);
    }
    if (int(b[5]) == x_tangent && int(a[5]) == x_tangent) {
      ++x_rows;
      worst_x = std::max(worst_x, (quaternion(b).normalized() * Eigen::Vector3d::UnitX() - line_direction).norm());
    }
  }
  std::cout << "kr6-every-statement.src through nurbs-plan: " << rows.size() << " rows (" << ptp_rows << " PTP); joint speed / URDF "
            << worst_joint << ", PTP joint speed / share " << worst_ptp << ", feed / $VEL.CP " << worst_v << ", omega / $VEL.ORI "
            << worst_w << ", X_TANGENT X off the line " << worst_x << "\n";
  EXPECT_GT(ptp_rows, 1000);
  EXPECT_GT(x_rows, 100);
  EXPECT_LT(worst_joint, 1.0);
  EXPECT_LE(worst_ptp, 1 + 1e-5);
  EXPECT_LE(worst_v, 1 + 1e-9);
  EXPECT_LE(worst_w, 1 + 1e-3);
  EXPECT_LT(worst_x, 1e-8);
}

TEST(NurbsPlanKrl, KrlOnAGantryAndBadProgramsAreRefusedAtTheirSource) {
  const auto dir = temp_dir("krl-bad");
  const std::string ok = write_file(dir / "ok.src", "DEF ok()\n  WAIT SEC 0.1\nEND\n");
  const RunResult gantry = run_nurbs_plan(ok + " --machine " + NURBSD_GANTRY_TOML);
  EXPECT_EQ(gantry.status, 1);
  EXPECT_NE(gantry.out.find("ok.src:1:1: error: a KRL program (.src) runs on a 6R robot; machine 'gantry-xyz' is a gantry_xyz"),
            std::string::npos)
      << gantry.out;
  const std::string bad = write_file(dir / "bad.src", "DEF bad()\n  $VEL.CP = 0.1\n  BAS(#INITMOV, 0)\nEND\n");
  const RunResult r = run_nurbs_plan(bad + " --machine " + NURBSD_KR6_TOML + " --check");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("bad.src:3:3: error:"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace nurbsd::test
