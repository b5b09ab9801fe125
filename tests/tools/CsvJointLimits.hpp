#pragma once
// nurbs-plan's CSV read back, and every joint (a robot's) or motor (a gantry's) checked against the
// machine file's speed, acceleration and jerk by the first, second and third differences of its
// setpoints at the cycle period, as a scope on the drives would: independent of nurbs-plan's own
// measurement. Test-only.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "MachineFile.hpp"
#include "RunNurbsPlan.hpp"

namespace nurbsd::test {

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

inline Csv read_csv(const std::string& path) {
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

inline Differences differences(const std::vector<double>& x, double h) {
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

inline Plan plan(const std::string& name, const std::string& text, const std::string& machine_file, const std::string& options) {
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
inline void expect_within_limits(const Plan& p, double cycle_s, const char* what) {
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

}  // namespace nurbsd::test
