// nurbs-plan on a program with a tool change, the spindle, coolant and a program stop, on the gantry
// (its [spindle]: 24000 rpm at 6000 rpm/s, within 2 %): each stop is told at its line and time, the
// machine stands there until --resume-at, the first cut waits for the spindle model to reach 12000 rpm
// while the rapid before it does not, and the CSV's spindle and tool columns (--spindle-columns) say so.
// Programs the machine cannot run are refused before any planning, at file:line:col.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "MachineCodesProgram.hpp"
#include "RunNurbsPlan.hpp"

namespace nurbsd::test {
namespace {

const std::string job = machine_codes_program;

struct Row {
  double t;
  Eigen::Vector3d p;
  double feed;
  int line;
  double spindle_rpm, spindle_actual_rpm;
  int tool;
};

std::vector<Row> read_rows(const std::string& csv, std::string& header) {
  std::ifstream in(csv);
  std::getline(in, header);
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> v;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) v.push_back(std::stod(cell));
    rows.push_back({v[0], {v[1], v[2], v[3]}, v[4], int(v[5]), v[v.size() - 3], v[v.size() - 2], int(v.back())});
  }
  return rows;
}

// "stop at t = 1.234 s: M0 at line 11" as nurbs-plan tells it: the time.
double stop_time(const std::string& out, const std::string& reason) {
  std::smatch m;
  const std::regex told("stop at t = ([0-9.]+) s: " + std::regex_replace(reason, std::regex(R"([()])"), R"(\$&)"));
  if (!std::regex_search(out, m, told)) {
    ADD_FAILURE() << "no stop '" << reason << "' in:\n" << out;
    return -1;
  }
  return std::stod(m[1]);
}

struct Planned {
  RunResult run;
  std::vector<Row> rows;
  std::string header;
};

Planned plan(const std::string& name, const std::string& args) {
  const auto dir = temp_dir("mcodes");
  const std::string ngc = write_file(dir / (name + ".ngc"), job);
  const std::string csv = (dir / (name + ".csv")).string();
  Planned p;
  p.run = run_nurbs_plan(ngc + " --machine " NURBSD_GANTRY_TOML " --spindle-columns --csv " + csv + " " + args);
  EXPECT_EQ(p.run.status, 0) << p.run.out;
  p.rows = read_rows(csv, p.header);
  return p;
}

// The rows stand still in [t0, t1].
void expect_standing(const std::vector<Row>& rows, double t0, double t1, const char* what) {
  const Row* first = nullptr;
  std::size_t n = 0;
  for (const Row& r : rows) {
    if (r.t < t0 || r.t > t1) continue;
    if (!first) first = &r;
    ++n;
    ASSERT_EQ(r.p, first->p) << what << ": moved at t = " << r.t;
    ASSERT_EQ(r.feed, 0.0) << what << " at t = " << r.t;
  }
  EXPECT_GT(n, 100u) << what;
}

TEST(NurbsPlanMachineCodes, StandsAtTheToolChangeUntilResumed) {
  const Planned held = plan("held", "");
  EXPECT_NE(held.run.out.find("stop at t = 0.000 s: change to tool 2 (M6 at line 3)"), std::string::npos) << held.run.out;
  EXPECT_NE(held.run.out.find("the machine stands at change to tool 2 (M6 at line 3)"), std::string::npos) << held.run.out;
  EXPECT_EQ(held.header.substr(held.header.size() - 35), "spindle_rpm,spindle_actual_rpm,tool");
  ASSERT_FALSE(held.rows.empty());
  EXPECT_EQ(held.rows.back().tool, 0);  // in the spindle once the operator is done
  EXPECT_EQ(held.rows.back().spindle_rpm, 0.0);
}

TEST(NurbsPlanMachineCodes, ResumesAtEachStopSpinsUpBeforeTheCutAndEnds) {
  // Where the M0 comes is what the first run says; the second resumes there too.
  const Planned first = plan("first", "--resume-at 0.5");
  const double m0 = stop_time(first.run.out, "M0 at line 11");
  ASSERT_GT(m0, 0.5);
  const Planned run = plan("whole", "--resume-at 0.5 --resume-at " + std::to_string(m0 + 0.5));
  EXPECT_EQ(stop_time(run.run.out, "M0 at line 11"), m0);
  const std::vector<Row>& rows = run.rows;
  ASSERT_FALSE(rows.empty());
  expect_standing(rows, 0.0, 0.5, "at M6");
  expect_standing(rows, m0, m0 + 0.5, "at M0");

  // The rapid runs while the spindle comes up; the cut starts only once it is at speed.
  const Row* rapid = nullptr;
  const Row* cut = nullptr;
  for (const Row& r : rows) {
    if (!rapid && r.line == 6 && r.feed > 0) rapid = &r;
    if (!cut && r.line == machine_codes_first_cut_line && r.feed > 0) cut = &r;
  }
  ASSERT_TRUE(rapid && cut);
  EXPECT_LT(rapid->spindle_actual_rpm, 12000.0 * 0.98);
  EXPECT_EQ(cut->spindle_rpm, 12000.0);
  EXPECT_GE(cut->spindle_actual_rpm, 12000.0 * 0.98);
  // 12000 rpm at 6000 rpm/s: 2 s from the resume, to within the 2 % tolerance.
  EXPECT_NEAR(cut->t, 0.5 + 2.0 * 0.98, 0.01);
  for (const Row& r : rows) {
    if (r.line >= machine_codes_first_cut_line && r.line <= 13 && r.feed > 0) {
      ASSERT_GE(r.spindle_actual_rpm, 12000.0 * 0.98) << r.t;
    }
  }
  EXPECT_EQ(rows.back().spindle_rpm, 0.0);  // M5
  for (const Row& r : rows) {
    if (r.t > 0.5) ASSERT_EQ(r.tool, 2) << r.t;
  }
  EXPECT_NE(run.run.out.find("spindle coming up to 12000 rpm before the cut at line 9"), std::string::npos) << run.run.out;
  EXPECT_EQ(run.run.out.find("stands at"), std::string::npos) << run.run.out;
}

TEST(NurbsPlanMachineCodes, RefusesWhatTheMachineCannotDoAtItsSource) {
  const auto dir = temp_dir("mcodes-bad");
  const auto refused = [&](const std::string& name, const std::string& text, const char* machine) {
    const RunResult r = run_nurbs_plan(write_file(dir / name, text) + " --machine " + machine);
    EXPECT_EQ(r.status, 1) << r.out;
    return r.out;
  };
  const std::string at = (dir / "").string();
  EXPECT_EQ(refused("s.ngc", "G21\nG0 X1\nS25000 M3\n", NURBSD_GANTRY_TOML),
            at + "s.ngc:3:1: error: S25000 is above the spindle's maximum of 24000 rpm ([spindle].max_rpm)\n");
  EXPECT_EQ(refused("t.ngc", "G21\nT7 M6\n", NURBSD_GANTRY_TOML),
            at + "t.ngc:2:4: error: M6: tool 7 is not in the machine's tool table\n");
  EXPECT_EQ(refused("m3.ngc", "G21\nS1000 M3\n", NURBSD_KR6_TOML),
            at + "m3.ngc:2:1: error: S1000: this machine has no spindle (no [spindle] in its machine file)\n");
  EXPECT_EQ(refused("m3b.ngc", "G21\nM3\n", NURBSD_KR6_TOML),
            at + "m3b.ngc:2:1: error: M3: this machine has no spindle (no [spindle] in its machine file)\n");
  const std::string g96 = refused("g96.ngc", "G21\nG96 M3 S200\n", NURBSD_GANTRY_TOML);
  EXPECT_TRUE(g96.starts_with(at + "g96.ngc:2:1: error: G96 (constant surface speed) is not supported")) << g96;
  // --motion-only plans the path as a machine without these codes would, G96 and all.
  const RunResult motion = run_nurbs_plan(write_file(dir / "g96m.ngc", "G21\nG96 M3 S200\nG1 X10 F600\nM0\nG1 X0\n") +
                                          " --machine " NURBSD_GANTRY_TOML " --motion-only");
  EXPECT_EQ(motion.status, 0) << motion.out;
}

}  // namespace
}  // namespace nurbsd::test
