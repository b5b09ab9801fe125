// The LinuxCNC NURBS example programs (real files written elsewhere, read in place from
// NURBSD_CORPUS): every valid one plans through nurbs-plan without error and within the chord
// tolerance; the invalid one is refused at its line and column; and the curves of a few are
// checked point by point against geomdl, built from the file's own numbers by a separate parser.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "RunNurbsPlan.hpp"
#include "interp/CurveBuilder.hpp"
#include "interp/GcodeInterpreter.hpp"
#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::test {
namespace {

namespace fs = std::filesystem;
const fs::path corpus = fs::path(NURBSD_CORPUS_DIR) / "linuxcnc-nurbs";

std::vector<std::string> corpus_files() {
  std::vector<std::string> names;
  if (fs::is_directory(corpus))
    for (const auto& e : fs::directory_iterator(corpus))
      if (e.path().extension() == ".ngc") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class CorpusPlan : public testing::TestWithParam<std::string> {};

TEST_P(CorpusPlan, PlansOrIsRefusedAtTheRightPlace) {
  const std::string file = (corpus / GetParam()).string();
  // Most of these programs start the spindle with G96 (constant surface speed), which a mill refuses
  // (CorpusPlanG96 below): their paths are planned with the machine codes left out.
  const RunResult r = run_nurbs_plan(file + " --machine " NURBSD_GANTRY_TOML " --json --motion-only");
  if (GetParam() == "G5-Curva_Stella-1_G5.ngc") {  // G2.2 is no G code (the file means G5.2)
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.out.find(GetParam() + ":12:1: error: G2.2 is not a G code"), std::string::npos) << r.out;
    return;
  }
  // nurbs-plan measures its own setpoints and refuses a plan that breaks a limit (issue #13); these
  // do, and say so at a line naming the limit. On the four tridents the parameter predictor sends the
  // setpoints back and forth by up to 0.4 mm per cycle right after the G1 into a G5.2 whose first
  // control point repeats the start (C'(u) = 0 there); on Chitarra-3 a jerk step inside the curve.
  // Before, nurbs-plan printed these plans as fine and exited 0. Left for the predictor's fix: when one
  // of them plans within every limit, this list must shrink.
  static const std::set<std::string> known_excess = {"G5-Curva_Chitarra-3_G5.ngc", "G5-trident-xy-yz-zx.ngc",
                                                     "G5-trident-xy.ngc", "G5-trident-yz.ngc", "G5-trident-zx.ngc"};
  if (known_excess.count(GetParam())) {
    EXPECT_NE(r.status, 0) << "plans within every limit now: take it off the list\n" << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex(GetParam() + R"(:[0-9]+:1: error: the setpoints exceed the [A-Za-z0-9_]+ (speed|acceleration|jerk) limit)")))
        << r.out;
    return;
  }
  ASSERT_EQ(r.status, 0) << r.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"("max_chord_error_mm": ([0-9.e+-]+))"))) << r.out;
  EXPECT_LE(std::stod(m[1]), 0.005) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"("peak_feed_mm_s": [1-9])"))) << r.out;
}

// With its machine codes, a program's `G96 M3 S200` is refused at load on the gantry, at the G96.
TEST(CorpusPlanG96, IsRefusedAtItsLine) {
  if (!fs::is_directory(corpus)) GTEST_SKIP() << "corpus folder " << corpus << " is absent";
  const std::string file = (corpus / "G6-UNIPA-2.ngc").string();
  const RunResult r = run_nurbs_plan(file + " --machine " NURBSD_GANTRY_TOML " --check");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find(file + ":8:1: error: G96 (constant surface speed) is not supported"), std::string::npos) << r.out;
}

// Without the corpus folder there is nothing to instantiate; CorpusPlanFolder says so.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CorpusPlan);
INSTANTIATE_TEST_SUITE_P(LinuxCncNurbs, CorpusPlan, testing::ValuesIn(corpus_files()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(CorpusPlanFolder, IsThere) {
  if (!fs::is_directory(corpus)) GTEST_SKIP() << "corpus folder " << corpus << " is absent (set NURBSD_CORPUS)";
  EXPECT_EQ(corpus_files().size(), 55u);
}

// nurbsd's curves of a program, at 201 parameters each, as `curve u x y z` lines.
std::size_t write_curve_points(const fs::path& program, const fs::path& out) {
  std::ifstream in(program);
  interp::GcodeInterpreter interpreter(in, program.string());
  interp::CurveBuilder builder(Eigen::Vector3d::Zero());
  std::ofstream points(out);
  points.precision(17);
  std::size_t curves = 0;
  while (auto block = interpreter.next_block()) {
    auto built = builder.build(*block);
    if (!built) continue;
    const auto* nurbs = dynamic_cast<const planner::Nurbs*>(built->curve.get());
    if (!nurbs) continue;
    for (int i = 0; i <= 200; ++i) {
      const double f = i / 200.0;
      const Eigen::Vector3d p = nurbs->point(nurbs->u_begin() + f * (nurbs->u_end() - nurbs->u_begin()));
      points << curves << ' ' << f << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    ++curves;
  }
  return curves;
}

TEST(CorpusCurvesAgainstGeomdl, PointByPoint) {
  if (!fs::is_directory(corpus)) GTEST_SKIP() << "corpus folder " << corpus << " is absent";
  for (const char* name : {"G6-Curva_Delfino-1.ngc", "G6-Curva_Stella-1.ngc", "G6-homer-1.ngc", "G6-Curva_Mazatrol-1-xy.ngc"}) {
    const fs::path points = temp_dir("geomdl") / (std::string(name) + ".points");
    const std::size_t curves = write_curve_points(corpus / name, points);
    ASSERT_GT(curves, 0u) << name;
    const std::string cmd = std::string(NURBSD_VENV_PYTHON) + " " + NURBSD_GEOMDL_SCRIPT + " " + (corpus / name).string() +
                            " " + points.string() + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::size_t peer_curves = 0;
    double worst = -1;
    ASSERT_EQ(std::fscanf(pipe, "%zu %lf", &peer_curves, &worst), 2) << "geomdl peer failed: " << cmd;
    pclose(pipe);
    EXPECT_EQ(peer_curves, curves) << name;
    EXPECT_LT(worst, 1e-9) << name;
    std::printf("[ %s ] %zu curves, %zu points, largest distance to geomdl %.3e mm\n", name, curves, curves * 201, worst);
  }
}

}  // namespace
}  // namespace nurbsd::test
