// Canned cycles: each move of G81, G82, G83, G73, G85 and G89 written out by hand from
// LinuxCNC's description of the cycle, in G17 and G18, G98 and G99, absolute and incremental.

#include <gtest/gtest.h>

#include "RunProgram.hpp"

namespace nurbsd::interp {
namespace {

using Eigen::Vector3d;
using test::run;

struct Step {
  char kind;  // 'r' rapid, 'f' feed, 'd' dwell
  Vector3d at;
};

std::vector<Step> steps(const std::string& program) {
  std::vector<Step> out;
  for (const MotionBlock& b : run(program)) {
    if (const auto* r = std::get_if<RapidMove>(&b.payload)) out.push_back({'r', r->end});
    if (const auto* l = std::get_if<LinearMove>(&b.payload)) {
      EXPECT_EQ(b.modal.path_mode, PathMode::exact_stop);
      out.push_back({'f', l->end});
    }
    if (std::holds_alternative<Dwell>(b.payload)) out.push_back({'d', Vector3d::Zero()});
  }
  return out;
}

void expect_steps(const std::string& program, const std::vector<Step>& expected) {
  std::vector<Step> got = steps(program);
  ASSERT_EQ(got.size(), expected.size()) << program;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].kind, expected[i].kind) << "step " << i << " of\n" << program;
    EXPECT_LT((got[i].at - expected[i].at).norm(), 1e-9)
        << "step " << i << ": " << got[i].at.transpose() << " expected " << expected[i].at.transpose();
  }
}

TEST(CannedCycle, G81DrillsEachHoleAndReturnsToTheStartHeight) {
  // G98: back to Z5 (above R2) after each hole; the second block keeps R and Z.
  expect_steps("G0 X0 Y0 Z5\nF100 G98 G81 X1 Y1 Z-3 R2\nX2\nG80\n",
               {{'r', {0, 0, 5}},
                {'r', {1, 1, 5}}, {'r', {1, 1, 2}}, {'f', {1, 1, -3}}, {'r', {1, 1, 5}},
                {'r', {2, 1, 5}}, {'r', {2, 1, 2}}, {'f', {2, 1, -3}}, {'r', {2, 1, 5}}});
}

TEST(CannedCycle, G99ReturnsToRAndG91RepeatsWithL) {
  // G91: R is 3 below Z5 (Z2), the depth 4 below R (Z-2), each repeat one X2 step on.
  expect_steps("G0 X0 Y0 Z5\nF100 G91 G99 G81 X2 Z-4 R-3 L2\n",
               {{'r', {0, 0, 5}},
                {'r', {2, 0, 5}}, {'r', {2, 0, 2}}, {'f', {2, 0, -2}}, {'r', {2, 0, 2}},
                {'r', {4, 0, 2}}, {'f', {4, 0, -2}}, {'r', {4, 0, 2}}});
}

TEST(CannedCycle, G83PecksOutToRAndG73BreaksTheChip) {
  // Q2 from R0 to Z-5: pecks to -2 and -4, then the bottom; back in to 0.254 above the last peck.
  expect_steps("G0 X0 Y0 Z0\nF100 G99 G83 Z-5 R0 Q2\n",
               {{'r', {0, 0, 0}},
                {'r', {0, 0, 0}},
                {'f', {0, 0, -2}}, {'r', {0, 0, 0}}, {'r', {0, 0, -1.746}},
                {'f', {0, 0, -4}}, {'r', {0, 0, 0}}, {'r', {0, 0, -3.746}},
                {'f', {0, 0, -5}}, {'r', {0, 0, 0}}});
  expect_steps("G0 X0 Y0 Z0\nF100 G99 G73 Z-5 R0 Q2\n",
               {{'r', {0, 0, 0}},
                {'r', {0, 0, 0}},
                {'f', {0, 0, -2}}, {'r', {0, 0, -1.746}},
                {'f', {0, 0, -4}}, {'r', {0, 0, -3.746}},
                {'f', {0, 0, -5}}, {'r', {0, 0, 0}}});
}

TEST(CannedCycle, G82AndG89DwellAtTheBottomG85AndG89FeedOut) {
  expect_steps("G0 X0 Y0 Z1\nF100 G98 G82 Z-1 R0 P0.5\n",
               {{'r', {0, 0, 1}}, {'r', {0, 0, 1}}, {'r', {0, 0, 0}}, {'f', {0, 0, -1}}, {'d', Vector3d::Zero()}, {'r', {0, 0, 1}}});
  expect_steps("G0 X0 Y0 Z1\nF100 G98 G89 Z-1 R0 P0.5\n",
               {{'r', {0, 0, 1}}, {'r', {0, 0, 1}}, {'r', {0, 0, 0}}, {'f', {0, 0, -1}}, {'d', Vector3d::Zero()}, {'f', {0, 0, 1}}});
  expect_steps("G0 X0 Y0 Z1\nF100 G99 G85 Z-1 R0\n",
               {{'r', {0, 0, 1}}, {'r', {0, 0, 1}}, {'r', {0, 0, 0}}, {'f', {0, 0, -1}}, {'f', {0, 0, 0}}, {'r', {0, 0, 0}}});
}

TEST(CannedCycle, G98ReturnsToWhereTheRunOfCycleBlocksBegan) {
  // The second block starts at R (G99 left it there), but G98 returns to Z5, the first block's start.
  expect_steps("G0 X0 Y0 Z5\nF100 G99 G81 X1 Z-1 R2\nG98 X2\n",
               {{'r', {0, 0, 5}},
                {'r', {1, 0, 5}}, {'r', {1, 0, 2}}, {'f', {1, 0, -1}}, {'r', {1, 0, 2}},
                {'r', {2, 0, 5}}, {'r', {2, 0, 2}}, {'f', {2, 0, -1}}, {'r', {2, 0, 5}}});
}

TEST(CannedCycle, InG18TheDrillGoesAlongY) {
  expect_steps("G18 G0 X0 Y5 Z0\nF100 G98 G81 X1 Z2 Y-1 R1\n",
               {{'r', {0, 5, 0}}, {'r', {1, 5, 2}}, {'r', {1, 1, 2}}, {'f', {1, -1, 2}}, {'r', {1, 5, 2}}});
}

TEST(CannedCycle, RefusalsNameTheirReason) {
  EXPECT_PROGRAM_ERROR("G0 Z5\nF100 G81 X1 Z3 R1\n", 2, 6, "R (1.0000) is below the depth Z (3.0000)");
  EXPECT_PROGRAM_ERROR("G0 Z5\nF100 G81 X1 Z-1\n", 2, 6, "G81 needs R");
  EXPECT_PROGRAM_ERROR("G0 Z5\nF100 G83 X1 Z-1 R1\n", 2, 6, "G83 needs Q");
  EXPECT_PROGRAM_ERROR("G84 X1 Z-1 R1\n", 1, 1, "needs the feed synchronised with the spindle");
  EXPECT_PROGRAM_ERROR("G0 Z5\nG81 X1 Z-1 R1\n", 2, 1, "G81 needs a feed rate");
}

}  // namespace
}  // namespace nurbsd::interp
