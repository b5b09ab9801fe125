// SCurveProfile against Ruckig: the same 1-DoF problems (position L, speeds v0 and v1, zero
// acceleration at both ends, the same limits) must take the same time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "planner/lookahead/SCurveProfile.hpp"

namespace nurbsd::planner {
namespace {

std::vector<double> ruckig_durations(const std::vector<SCurveProfile::Input>& problems) {
  // One file per test: ctest runs the tests of this executable in parallel.
  const std::string in_path =
      testing::TempDir() + "scurve_ruckig_" + testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
  {
    std::ofstream in(in_path);
    in.precision(17);
    for (const SCurveProfile::Input& p : problems)
      in << p.length << ' ' << p.v_start << ' ' << p.v_end << ' ' << p.limits.v_max << ' ' << p.limits.a_max << ' '
         << p.limits.j_max << '\n';
  }
  const std::string cmd = std::string(NURBSD_VENV_PYTHON) + " " + NURBSD_RUCKIG_SCRIPT + " < " + in_path;
  std::vector<double> out;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return out;
  char line[128];
  while (std::fgets(line, sizeof line, pipe)) out.push_back(std::strtod(line, nullptr));
  pclose(pipe);
  return out;
}

void expect_same_durations(const std::vector<SCurveProfile::Input>& problems) {
  const std::vector<double> peer = ruckig_durations(problems);
  ASSERT_EQ(peer.size(), problems.size()) << "Ruckig script failed (venv " << NURBSD_VENV_PYTHON << ")";
  double worst = 0.0;
  for (size_t i = 0; i < problems.size(); ++i) {
    SCurveProfile profile;
    ASSERT_TRUE(SCurveProfile::calculate(problems[i], profile).ok());
    const double rel = std::abs(profile.duration() - peer[i]) / peer[i];
    worst = std::max(worst, rel);
    EXPECT_LT(rel, 1e-6) << "L=" << problems[i].length << " v0=" << problems[i].v_start << " v1=" << problems[i].v_end
                         << " limits " << problems[i].limits.v_max << ' ' << problems[i].limits.a_max << ' '
                         << problems[i].limits.j_max << ": ours " << profile.duration() << ", Ruckig " << peer[i];
  }
  testing::Test::RecordProperty("worst_relative_duration_difference", std::to_string(worst));
  std::printf("worst relative duration difference to Ruckig over %zu problems: %.3g\n", problems.size(), worst);
}

std::vector<SCurveProfile::Input> random_problems(unsigned seed, bool rest_to_rest, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<SCurveProfile::Input> out;
  SCurveProfile scratch;
  while (static_cast<int>(out.size()) < count) {
    SCurveProfile::Input in;
    in.limits = {1.0 + 400.0 * u(rng), 10.0 + 5000.0 * u(rng), 100.0 + 100000.0 * u(rng)};
    in.v_start = rest_to_rest ? 0.0 : in.limits.v_max * u(rng);
    in.v_end = rest_to_rest ? 0.0 : in.limits.v_max * u(rng);
    in.length = std::pow(10.0, -2.0 + 4.0 * u(rng));
    if (SCurveProfile::calculate(in, scratch).ok()) out.push_back(in);  // Ruckig solves the unreachable ones by reversing
  }
  return out;
}

TEST(SCurvePeer, RestToRestMatchesRuckig) { expect_same_durations(random_problems(11, true, 1000)); }

TEST(SCurvePeer, StartAndEndSpeedsMatchRuckig) { expect_same_durations(random_problems(12, false, 1000)); }

}  // namespace
}  // namespace nurbsd::planner
