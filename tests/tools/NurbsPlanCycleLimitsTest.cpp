// The four places issue #13 found where the setpoints broke a limit that the continuous-time plan
// kept, measured from nurbs-plan's CSV as a scope on the drives would: first, second and third
// differences of consecutive setpoints at the cycle period, per joint (a robot's) and per motor (a
// gantry's), against the machine file's limits; and the chord between setpoints around a corner.
//  - KR6, KRL #VAR: a tangent join where the tool's turn rate steps (joint A6's speed jumped).
//  - KR6, x_tangent_pose: G1 into a tangent G2 (the turn rate steps from 0 to v k).
//  - gantry at 33.3 Hz: a G0 into the paper's G06.2 circle at a right angle (the corner was cut).
//  - gantry at 1 kHz: a G61 square (two corners passed at a^2/j instead of stopped).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "MachineFile.hpp"
#include "RunNurbsPlan.hpp"

namespace nurbsd::test {
namespace {

struct Csv {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<double>> rows;
  std::vector<double> col(const std::string& name) const {
    std::vector<double> out;
    const std::size_t c = column.at(name);
    for (const auto& r : rows) out.push_back(r[c]);
    return out;
  }
};

Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  Csv csv;
  {
    std::istringstream h(line);
    for (std::size_t i = 0; std::getline(h, cell, ','); ++i) csv.column[cell] = i;
  }
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream s(line);
    while (std::getline(s, cell, ',')) v.push_back(std::stod(cell));
    csv.rows.push_back(std::move(v));
  }
  return csv;
}

// Largest |k-th difference| / T^k of a column, k = 1..3, and the row where it is (of its last sample).
struct Differences {
  double peak[3] = {0, 0, 0};
  std::size_t row[3] = {0, 0, 0};
};

Differences differences(const std::vector<double>& x, double h) {
  Differences d;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double d1 = x[i] - x[i - 1];
    double dk[3] = {d1, 0, 0};
    if (i >= 2) dk[1] = x[i] - 2 * x[i - 1] + x[i - 2];
    if (i >= 3) dk[2] = x[i] - 3 * x[i - 1] + 3 * x[i - 2] - x[i - 3];
    for (int k = 0; k < 3; ++k) {
      const double v = std::abs(dk[k]) / std::pow(h, k + 1);
      if (v > d.peak[k]) d.peak[k] = v, d.row[k] = i;
    }
  }
  return d;
}

struct Plan {
  Csv csv;
  machine::MachineFile machine;
  double cycle = 0.0;
  RunResult run;
};

Plan plan(const std::string& name, const std::string& text, const std::string& machine_file, const std::string& options) {
  const auto dir = temp_dir("cycle-limits");
  const std::string program = write_file(dir / name, text), csv = (dir / (name + ".csv")).string();
  Plan p;
  p.run = run_nurbs_plan(program + " --machine " + machine_file + " --csv " + csv + " " + options);
  p.csv = read_csv(csv);
  p.machine = machine::load_machine_file(machine_file);
  p.cycle = p.machine.limits.cycle_s;
  return p;
}

// Every joint (robot: j1..j6 in deg) or motor (gantry: motor_NAME in mm) within its speed, acceleration
// and jerk (where set) by the k-th differences, up to what the CSV's 1e-9 rounding can add (2^k * 5e-10
// / T^k). Returns the worst ratio of each kind for the message.
void expect_within_limits(const Plan& p, double cycle_s, const char* what) {
  const auto joints = p.machine.kinematics.kinematics->joints();
  const bool robot = p.machine.kinematics.kinematics->cartesian_dof() == 6;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const kinematics::JointLimit& limit = joints[j];
    const std::string column = robot ? "j" + std::to_string(j + 1) : "motor_" + limit.name;
    const Differences d = differences(p.csv.col(column), cycle_s);
    const double limits[3] = {kinematics::to_user_units(limit, limit.max_velocity), kinematics::to_user_units(limit, limit.max_accel),
                              kinematics::to_user_units(limit, limit.max_jerk)};
    const char* kind[3] = {"speed", "acceleration", "jerk"};
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(limits[k])) continue;
      const double rounding = std::pow(2.0, k + 1) * 5e-10 / std::pow(cycle_s, k + 1);
      std::printf("[ %s ] %s %s: %.4f of its limit (row %zu)\n", what, limit.name.c_str(), kind[k], d.peak[k] / limits[k],
                  d.row[k]);
      EXPECT_LE(d.peak[k], limits[k] + rounding)
          << what << ": " << limit.name << " " << kind[k] << " " << d.peak[k] << " > " << limits[k] << " at row " << d.row[k]
          << " (line " << p.csv.rows[d.row[k]][p.csv.column.at("line")] << ")";
    }
  }
}

double distance_to_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double f = l2 > 0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + f * ab - x).norm();
}

// How far the corner point is from the polyline of the setpoints before t_end (program coordinates): the
// chord that cuts the corner; and from the nearest setpoint (0 for a true stop there).
struct CornerPass {
  double cut = 1e300, nearest = 1e300;
};

CornerPass corner_pass(const Csv& csv, const Eigen::Vector3d& corner, double t_end) {
  const auto t = csv.col("t"), x = csv.col("x"), y = csv.col("y"), z = csv.col("z");
  CornerPass pass;
  for (std::size_t i = 0; i < x.size() && t[i] < t_end; ++i) {
    const Eigen::Vector3d p(x[i], y[i], z[i]);
    pass.nearest = std::min(pass.nearest, (p - corner).norm());
    if (i > 0) pass.cut = std::min(pass.cut, distance_to_segment(corner, {x[i - 1], y[i - 1], z[i - 1]}, p));
  }
  return pass;
}

// The shipped KR6 with its URDF found from a copy.
std::string kr6_with(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(NURBSD_KR6_TOML);
  std::stringstream text;
  text << in.rdbuf();
  std::string toml = text.str();
  auto replace = [&](const std::string& a, const std::string& b) {
    const std::size_t at = toml.find(a);
    if (at == std::string::npos) throw std::runtime_error("kr6r900.toml lacks " + a);
    toml.replace(at, a.size(), b);
  };
  replace("urdf = \"kr6r900.urdf\"", "urdf = \"" + (std::filesystem::path(NURBSD_KR6_TOML).parent_path() / "kr6r900.urdf").string() + "\"");
  if (!from.empty()) replace(from, to);
  return write_file(temp_dir("cycle-limits") / (name + ".toml"), toml);
}

TEST(NurbsPlanCycleLimits, Kr6TurnRateStepAtATangentKrlJoin) {
  // Four LINs around a 200 mm square at 250 mm/s; the second turns the tool 60 deg about Z, the third
  // goes on along the same straight line with that orientation: a tangent join where the turn rate
  // steps from 0.3 deg/mm to 0.
  const Plan p = plan("turn-step.src",
                      "DEF turn_step()\n"
                      "  $BASE = {X 500, Y 0, Z 250, A 0, B 0, C 0}\n"
                      "  PTP {X -100, Y -100, Z 0, A 0, B 90, C 0}\n"
                      "  $VEL.CP = 0.25\n"
                      "  $ORI_TYPE = #VAR\n"
                      "  LIN {X 100, Y -100, Z 0, A 0, B 90, C 0}\n"
                      "  LIN {X 100, Y 0, Z 0, A 60, B 90, C 0}\n"
                      "  LIN {X 100, Y 100, Z 0, A 60, B 90, C 0}\n"
                      "  LIN {X -100, Y 100, Z 0, A 60, B 90, C 0}\n"
                      "END\n",
                      kr6_with("kr6", "", ""), "");
  ASSERT_EQ(p.run.status, 0) << p.run.out;
  expect_within_limits(p, p.cycle, "KR6 KRL #VAR turn step");
}

TEST(NurbsPlanCycleLimits, Kr6XTangentPoseLineIntoTangentArc) {
  // Tool X along the tangent: on the line it does not turn, on the arc at v k. Starts along -X, where
  // the fixed tool orientation's X points.
  const Plan p = plan("tangent-arc.ngc",
                      "G21 G90 G17 G64 G54\nG1 F15000 X-50 Y0 Z0\nG3 X-100 Y-50 I0 J-50\nM2\n",
                      kr6_with("kr6-tangent", "solver = \"opw\"", "solver = \"opw\"\norientation_mode = \"x_tangent_pose\""), "");
  ASSERT_EQ(p.run.status, 0) << p.run.out;
  expect_within_limits(p, p.cycle, "KR6 x_tangent_pose G1 into G3");
}

TEST(NurbsPlanCycleLimits, GantryAtThePapersCycleStopsAtAG0IntoTheCircle) {
  // The paper's sample at 33.3 Hz with a 0.05 mm tolerance: the G0 along +X meets the circle, which
  // starts along +Y, at (200, 0, 0) in G54.
  std::ifstream in(std::string(NURBSD_SAMPLES_DIR) + "/paper-circle.ngc");
  std::stringstream text;
  text << in.rdbuf();
  const Plan p = plan("paper-circle.ngc", text.str(), NURBSD_GANTRY_TOML, "--cycle-hz 33.3 --tolerance 0.05");
  ASSERT_EQ(p.run.status, 0) << p.run.out;
  // Before the circle comes back to its start, 32 s later.
  const CornerPass pass = corner_pass(p.csv, {200, 0, 0}, 10.0);
  std::printf("[ gantry 33.3 Hz ] the corner is %.6f mm from the setpoints' polyline, %.6f mm from the nearest\n",
              pass.cut, pass.nearest);
  EXPECT_LE(pass.cut, 0.05 + 1e-9);
  // The junction speed a 33.3 Hz cycle allows at a right angle is below one cycle of path acceleration
  // (2 d / (T sin 45 deg) = 4.7 mm/s < A T = 45 mm/s): a stop, and a true one, with a setpoint there.
  EXPECT_LE(pass.nearest, 1e-9) << "the corner is passed, not stopped at";
  expect_within_limits(p, 1.0 / 33.3, "gantry 33.3 Hz G0 into G06.2");
}

TEST(NurbsPlanCycleLimits, GantryG61SquareStopsAtEveryCorner) {
  const Plan p = plan("g61-square.ngc",
                      "G21 G90 G17 G61 G54\nG1 F6000 X100 Y0\nX100 Y100\nX0 Y100\nX0 Y0\nM2\n", NURBSD_GANTRY_TOML,
                      "--max-accel 1000 --max-jerk 79000");
  ASSERT_EQ(p.run.status, 0) << p.run.out;
  // Exact stop: a setpoint at each corner (and so no velocity step across it).
  for (const Eigen::Vector3d& corner : {Eigen::Vector3d(100, 0, 0), Eigen::Vector3d(100, 100, 0), Eigen::Vector3d(0, 100, 0)})
    EXPECT_LE(corner_pass(p.csv, corner, 1e9).nearest, 1e-9) << "no setpoint at the corner " << corner.transpose();
  expect_within_limits(p, p.cycle, "gantry G61 square");
}

}  // namespace
}  // namespace nurbsd::test
