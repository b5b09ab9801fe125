// One inverse-kinematics call: the closed-form OPW solver against Orocos KDL's
// ChainIkSolverPos_LMA on the same KR6 poses and seeds; forward kinematics; the damped-least-
// squares solver on the UR5-style arm; the per-cycle joint motion estimate.
#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <random>
#include <vector>

#include "kinematics/DampedLeastSquaresIk.hpp"
#include "kinematics/JointMotionEstimator.hpp"
#include "kinematics/OpwKinematics.hpp"

namespace nurbsd::kinematics {
namespace {

std::string machine(const char* file) { return std::string(NURBSD_SOURCE_DIR) + "/machines/" + file; }

// Poses from random configurations inside the travel, each with a seed 0.05 rad (rms) away.
struct Case {
  Eigen::Isometry3d pose;
  JointVector seed;
};

std::vector<Case> make_cases(const Kinematics& kin, int n) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<Case> cases;
  while (static_cast<int>(cases.size()) < n) {
    JointVector q(6);
    for (int i = 0; i < 6; ++i) {
      const JointLimit& j = kin.joints()[i];
      q[i] = std::uniform_real_distribution<double>(std::max(j.min, -M_PI) + 0.2, std::min(j.max, M_PI) - 0.2)(rng);
    }
    if (std::abs(q[4]) < 0.1) continue;  // keep away from the wrist singularity for both solvers
    JointVector seed = q;
    for (int i = 0; i < 6; ++i) seed[i] += noise(rng);
    cases.push_back({kin.forward(q), seed});
  }
  return cases;
}

const OpwKinematics& kr6() {
  static const OpwKinematics k(SerialChain::from_urdf_file(machine("kr6r900.urdf"), "base_link", "tool0"));
  return k;
}
const DampedLeastSquaresIk& ur5() {
  static const DampedLeastSquaresIk k(SerialChain::from_urdf_file(machine("ur5.urdf"), "world", "tool0"));
  return k;
}
const std::vector<Case>& kr6_cases() {
  static const std::vector<Case> c = make_cases(kr6(), 1024);
  return c;
}

bool kdl_kr6(KDL::Chain& chain) {
  KDL::Tree tree;
  return kdl_parser::treeFromFile(machine("kr6r900.urdf"), tree) && tree.getChain("base_link", "tool0", chain);
}

void BM_OpwInverse(benchmark::State& state) {
  const auto& cases = kr6_cases();
  JointVector q;
  size_t i = 0, failed = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ % cases.size()];
    failed += !kr6().inverse(c.pose, c.seed, q);
    benchmark::DoNotOptimize(q.data());
  }
  state.counters["failed"] = static_cast<double>(failed);
}
BENCHMARK(BM_OpwInverse);

void BM_OpwAllEightBranches(benchmark::State& state) {
  const auto& cases = kr6_cases();
  OpwSolutions all;
  size_t i = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ % cases.size()];
    kr6().solve_all(c.pose, c.seed, all);
    benchmark::DoNotOptimize(all.q.data());
  }
}
BENCHMARK(BM_OpwAllEightBranches);

// KDL in metres; eps is LMA's bound on the weighted squared error.
void BM_KdlLmaInverse(benchmark::State& state) {
  KDL::Chain chain;
  if (!kdl_kr6(chain)) {
    state.SkipWithError("kdl_parser could not read the KR6");
    return;
  }
  KDL::ChainIkSolverPos_LMA lma(chain, std::pow(10.0, -static_cast<double>(state.range(0))));
  std::vector<KDL::Frame> poses;
  std::vector<KDL::JntArray> seeds;
  for (const Case& c : kr6_cases()) {
    const Eigen::Matrix3d& r = c.pose.linear();
    const Eigen::Vector3d p = c.pose.translation() / 1000.0;
    poses.emplace_back(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                       KDL::Vector(p.x(), p.y(), p.z()));
    KDL::JntArray s(6);
    for (int j = 0; j < 6; ++j) s(j) = c.seed[j];
    seeds.push_back(s);
  }
  KDL::JntArray out(6);
  size_t i = 0, failed = 0;
  for (auto _ : state) {
    const size_t k = i++ % poses.size();
    failed += lma.CartToJnt(seeds[k], poses[k], out) < 0;
    benchmark::DoNotOptimize(out.data.data());
  }
  state.counters["failed"] = static_cast<double>(failed);
}
BENCHMARK(BM_KdlLmaInverse)->Arg(5)->Arg(12)->ArgName("eps_exp");

// Accuracy of the two inverse solvers on the same poses and seeds (tools/bench pairs it with the
// timings above): worst position (mm) and orientation (rad) error of the forward kinematics of each
// answer against the asked pose, KDL at its tight tolerance.
void BM_IkAccuracyOpwVsKdl(benchmark::State& state) {
  KDL::Chain chain;
  if (!kdl_kr6(chain)) {
    state.SkipWithError("kdl_parser could not read the KR6");
    return;
  }
  KDL::ChainIkSolverPos_LMA lma(chain, 1e-12);
  auto error = [](const Eigen::Isometry3d& want, const Eigen::Isometry3d& got) {
    const double angle = Eigen::AngleAxisd(want.linear().transpose() * got.linear()).angle();
    return std::pair{(want.translation() - got.translation()).norm(), angle};
  };
  double opw_pos = 0, opw_rot = 0, kdl_pos = 0, kdl_rot = 0;
  size_t opw_failed = 0, kdl_failed = 0;
  for (auto _ : state) {
    for (const Case& c : kr6_cases()) {
      JointVector q;
      if (kr6().inverse(c.pose, c.seed, q)) {
        const auto [p, r] = error(c.pose, kr6().forward(q));
        opw_pos = std::max(opw_pos, p), opw_rot = std::max(opw_rot, r);
      } else {
        ++opw_failed;
      }
      KDL::JntArray seed(6), out(6);
      seed.data = c.seed;
      const Eigen::Vector3d t = c.pose.translation() / 1000.0;
      KDL::Frame pose(KDL::Vector(t.x(), t.y(), t.z()));
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(pose.M.data) = c.pose.linear();
      if (lma.CartToJnt(seed, pose, out) >= 0) {
        const auto [p, r] = error(c.pose, kr6().forward(out.data));
        kdl_pos = std::max(kdl_pos, p), kdl_rot = std::max(kdl_rot, r);
      } else {
        ++kdl_failed;
      }
    }
  }
  state.counters["poses"] = static_cast<double>(kr6_cases().size());
  state.counters["opw_max_pos_err_mm"] = opw_pos;
  state.counters["opw_max_rot_err_rad"] = opw_rot;
  state.counters["opw_failed"] = static_cast<double>(opw_failed);
  state.counters["kdl_max_pos_err_mm"] = kdl_pos;
  state.counters["kdl_max_rot_err_rad"] = kdl_rot;
  state.counters["kdl_failed"] = static_cast<double>(kdl_failed);
}
BENCHMARK(BM_IkAccuracyOpwVsKdl)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_SerialForward(benchmark::State& state) {
  const auto& cases = kr6_cases();
  size_t i = 0;
  for (auto _ : state) {
    const Eigen::Isometry3d pose = kr6().forward(cases[i++ % cases.size()].seed);
    benchmark::DoNotOptimize(pose.data());
  }
}
BENCHMARK(BM_SerialForward);

void BM_KdlForward(benchmark::State& state) {
  KDL::Chain chain;
  if (!kdl_kr6(chain)) {
    state.SkipWithError("kdl_parser could not read the KR6");
    return;
  }
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::vector<KDL::JntArray> qs;
  for (const Case& c : kr6_cases()) {
    KDL::JntArray s(6);
    for (int j = 0; j < 6; ++j) s(j) = c.seed[j];
    qs.push_back(s);
  }
  KDL::Frame f;
  size_t i = 0;
  for (auto _ : state) {
    fk.JntToCart(qs[i++ % qs.size()], f);
    benchmark::DoNotOptimize(f.p.data);
  }
}
BENCHMARK(BM_KdlForward);

void BM_SerialJacobian(benchmark::State& state) {
  const auto& cases = kr6_cases();
  Jacobian j;
  size_t i = 0;
  for (auto _ : state) {
    kr6().jacobian(cases[i++ % cases.size()].seed, j);
    benchmark::DoNotOptimize(j.data());
  }
}
BENCHMARK(BM_SerialJacobian);

void BM_DlsInverse(benchmark::State& state) {
  static const std::vector<Case> cases = make_cases(ur5(), 1024);
  JointVector q;
  size_t i = 0, failed = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ % cases.size()];
    failed += !ur5().inverse(c.pose, c.seed, q);
    benchmark::DoNotOptimize(q.data());
  }
  state.counters["failed"] = static_cast<double>(failed);
}
BENCHMARK(BM_DlsInverse);

// The per-cycle case: the seed is the previous setpoint, 1 ms earlier on a path.
void BM_DlsInverseTracking(benchmark::State& state) {
  JointVector from(6), to(6);
  from << 0.2, -1.6, 1.4, -1.2, -1.5, 0.3;
  to << 1.0, -1.1, 0.9, -0.7, -1.2, 1.5;
  std::vector<Case> path;
  for (int k = 0; k <= 1000; ++k) {
    const JointVector q = from + (to - from) * (k / 1000.0);
    path.push_back({ur5().forward(q), path.empty() ? q : from + (to - from) * ((k - 1) / 1000.0)});
  }
  JointVector q;
  size_t i = 0;
  for (auto _ : state) {
    const Case& c = path[i++ % path.size()];
    benchmark::DoNotOptimize(ur5().inverse(c.pose, c.seed, q));
  }
}
BENCHMARK(BM_DlsInverseTracking);

void BM_JointMotionQuadraticFit(benchmark::State& state) {
  JointMotionEstimator est(6);
  JointVector q = JointVector::Zero(6);
  JointMotion m;
  double t = 0;
  for (auto _ : state) {
    q.array() += 1e-4;
    est.push(t += 1e-3, q);
    if (est.ready()) est.quadratic_fit(m);
    benchmark::DoNotOptimize(m.velocity.data());
  }
}
BENCHMARK(BM_JointMotionQuadraticFit);

}  // namespace
}  // namespace nurbsd::kinematics

BENCHMARK_MAIN();
