// Run from a line of a KRL program on the KR6 with CAN drives (machines/kr6r900-can.toml), simulated on
// the loopback bus: the approach is a reduced-speed PTP to the joints where the full run stands when
// the line starts, then the full run's own setpoints (what the drives were sent, read off the bus by
// an independent node); a line the motion blends into runs from rest at its programmed start, with the
// settings the lines before it made; lines inside a SPLINE and outside the motions are refused with
// file:line:col and nothing moves. Expected poses come from the program text (KUKA frames in $BASE)
// through the machine's own inverse kinematics.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "interp/krl/KukaFrame.hpp"
#include "tests/tools/nurbsd/BusRecorder.hpp"
#include "tests/tools/nurbsd/Kr6ExecutorSuite.hpp"

namespace {

using namespace std::chrono_literals;
using nurbsd::daemon::ExecutorSnapshot;
using nurbsd::daemon::MotionJobExecutor;
using nurbsd::daemon::ProgramText;
using nurbsd::daemon::test::BusRecorder;
using Counts = std::array<std::int32_t, 6>;

constexpr double counts_per_deg = 1000.0;  // every joint's drive in kr6r900-can.toml (sign 1, offset 0)

std::string sample() {
  std::ifstream in(std::string(NURBSD_SOURCE_DIR) + "/machines/samples/kr6-sample.src");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class RunFromKrlLine : public nurbsd::daemon::test::Kr6ExecutorSuite<RunFromKrlLine> {
 protected:
  void SetUp() override { reset_a_fault(); }
  static ExecutorSnapshot wait_end() { return Kr6ExecutorSuite::wait_end(60s); }
  static nurbsd::kinematics::JointVector joints() {
    const ExecutorSnapshot s = nurbsd::daemon::test::poll(*executor_);
    nurbsd::kinematics::JointVector q(6);
    for (int j = 0; j < 6; ++j) q[j] = nurbsd::kinematics::from_user_units(k().joints()[std::size_t(j)], s.joints.at(std::size_t(j)));
    return q;
  }
  // The joints (counts) of a KUKA pose in $BASE = {X 500, Y 0, Z 250}, nearest the sample's home.
  static Counts counts_at(double x, double y, double z, double a, double b, double c) {
    const Eigen::Isometry3d kuka = Eigen::Translation3d(500, 0, 250) * nurbsd::interp::krl::frame_from_xyzabc(x, y, z, a, b, c);
    Eigen::Isometry3d tool = kuka;
    tool.linear() = kuka.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    nurbsd::kinematics::JointVector home(6), q(6);
    home << 0, -M_PI / 2, M_PI / 2, 0, M_PI / 4, 0;
    EXPECT_TRUE(k().inverse(tool, home, q));
    Counts out{};
    for (int j = 0; j < 6; ++j) out[std::size_t(j)] = std::int32_t(std::lround(q[j] * 180.0 / M_PI * counts_per_deg));
    return out;
  }
  // The six targets of each cycle that has all six, consecutive repeats as one.
  static std::vector<Counts> targets(const std::vector<BusRecorder::Cycle>& cycles) {
    std::vector<Counts> out;
    for (const auto& c : cycles) {
      if (c.target.size() < 6) continue;
      Counts t{};
      for (int n = 1; n <= 6; ++n) t[std::size_t(n - 1)] = c.target.at(n);
      if (out.empty() || out.back() != t) out.push_back(t);
    }
    return out;
  }
  static std::vector<Counts> run(const std::function<void()>& start) {
    BusRecorder bus(drives_->attach());
    start();
    EXPECT_EQ(wait_end().fault, "");
    std::this_thread::sleep_for(50ms);
    return targets(bus.cycles());
  }
  static Eigen::Vector3d tool_point(const Counts& c) {
    nurbsd::kinematics::JointVector q(6);
    for (int j = 0; j < 6; ++j) q[j] = c[std::size_t(j)] / counts_per_deg * M_PI / 180.0;
    return k().forward(q).translation();
  }
};

std::size_t first_at(const std::vector<Counts>& v, const Counts& c) {
  return std::size_t(std::find(v.begin(), v.end(), c) - v.begin());
}

// Line 14 (LIN {X 50, Y 0, Z 0}, a partial target after the PTP of line 10, in $BASE with $VEL.CP,
// $VEL.ORI1 and #CONSTANT set before it): from line 14 on the drives get what the full run sent them.
TEST_F(RunFromKrlLine, TheSampleFromALineSendsTheFullRunsOwnSetpointsAfterAReducedSpeedPtp) {
  const ProgramText program{"kr6-sample.src", {}, sample()};
  ASSERT_TRUE(executor_->load(program).ok);
  const std::vector<Counts> full = run([] { ASSERT_TRUE(executor_->start().ok); });
  // Elsewhere, then line 14: checked first (nothing moves), then run.
  ASSERT_TRUE(executor_->jog("A1 30 10").ok);
  ASSERT_EQ(wait_end().fault, "");
  ASSERT_TRUE(executor_->load(program).ok);
  const auto before = joints();
  const auto check = executor_->start_at(14, true);
  ASSERT_TRUE(check.ok) << check.message;
  EXPECT_NE(check.message.find("line 14: approach PTP at 10 % of the joints' speed and acceleration to A1 "), std::string::npos)
      << check.message;
  EXPECT_NE(check.message.find("the tool at X 500.000 Y 0.000 Z 250.000 mm, A 0.000 B 90.000 C 0.000 deg"), std::string::npos)
      << check.message;
  EXPECT_NE(check.message.find("then the full run's own setpoints from there"), std::string::npos) << check.message;
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(joints(), before) << "check moves nothing";
  const std::vector<Counts> resumed = run([] {
    const auto started = executor_->start_at(14, false);
    ASSERT_TRUE(started.ok) << started.message;
  });
  // Where line 14 starts: the PTP of line 10 to {X 0, Y 0, Z 0, A 0, B 90, C 0}.
  const Counts start = counts_at(0, 0, 0, 0, 90, 0);
  // The robot powers on there too (the G54 origin, tool down): the full run's is after its PTP home.
  const std::vector<Counts> after_home(full.begin() + long(first_at(full, {0, -90000, 90000, 0, 45000, 0})), full.end());
  const std::size_t a = first_at(after_home, start), b = first_at(resumed, start);
  ASSERT_LT(a, after_home.size()) << "the full run never stood at line 14's start";
  ASSERT_LT(b, resumed.size()) << "the approach did not end at line 14's start";
  const std::vector<Counts> tail_full(after_home.begin() + long(a), after_home.end()),
      tail_resumed(resumed.begin() + long(b), resumed.end());
  EXPECT_GT(tail_full.size(), 500u);
  EXPECT_EQ(tail_full.size(), tail_resumed.size());
  EXPECT_TRUE(tail_full == tail_resumed) << "the setpoints from line 14 differ from the full run's";
  // The approach: from 10 deg away on A1, at 10 % of A1's speed it takes longer than the full run's PTP
  // of line 10 at $VEL_AXIS[1] = 50 % took for its own way there.
  EXPECT_GT(b, 10u);
}

TEST_F(RunFromKrlLine, LinesInsideASplineOrOutsideTheMotionsAreRefusedAtTheirLineAndNothingMoves) {
  ASSERT_TRUE(executor_->load({"kr6-sample.src", {}, sample()}).ok);
  const auto before = joints();
  const auto refused = [](int line) { return executor_->start_at(line, false); };
  const auto spline = refused(18);
  EXPECT_FALSE(spline.ok);
  EXPECT_EQ(spline.message,
            "kr6-sample.src:18:5: error: start at line 18: it is inside the SPLINE of lines 17 to 21, which runs as one "
            "motion: start at line 17");
  const auto header = refused(6);
  EXPECT_FALSE(header.ok);
  EXPECT_EQ(header.message,
            "kr6-sample.src:6:3: error: start at line 6: no motion before it (the first is at line 9): a plain start does "
            "the same");
  const auto end = refused(24);
  EXPECT_FALSE(end.ok);
  EXPECT_EQ(end.message, "kr6-sample.src:24:1: error: start at line 24: no motion from it on (the last begins at line 23)");
  const auto beyond = refused(40);
  EXPECT_FALSE(beyond.ok);
  EXPECT_EQ(beyond.message, "kr6-sample.src: start at line 40: the program has lines 1 to 24");
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(joints(), before);
  // The SPLINE's own line is a motion: it may be selected (the WAIT before it leaves the robot at rest).
  const auto at_spline = executor_->start_at(17, true);
  EXPECT_TRUE(at_spline.ok) << at_spline.message;
}

// Line 9 follows a LIN approximated with C_DIS: the full run blends past its start. The selected LIN
// runs from rest at its programmed start (the corner X 560 Y 0), along its programmed line X = 560, at
// the $VEL.CP of line 8, its partial target completed from line 7's.
TEST_F(RunFromKrlLine, ALineTheRunBlendsIntoRunsFromRestAtItsProgrammedStartWithTheSettingsBeforeIt) {
  const std::string text =
      "DEF cdis()\n"
      "  $BASE = {X 500, Y 0, Z 250, A 0, B 0, C 0}\n"
      "  PTP {A1 0, A2 -90, A3 90, A4 0, A5 45, A6 0}\n"
      "  PTP {X 0, Y 0, Z 0, A 0, B 90, C 0}\n"
      "  $VEL.CP = 0.1\n"
      "  $APO.CDIS = 5\n"
      "  LIN {X 60, Y 0, Z 0} C_DIS\n"
      "  $VEL.CP = 0.05\n"
      "  LIN {Y 40}\n"
      "  LIN {X 0}\n"
      "END\n";
  ASSERT_TRUE(executor_->load({"cdis.src", {}, text}).ok);
  const auto check = executor_->start_at(9, true);
  ASSERT_TRUE(check.ok) << check.message;
  EXPECT_NE(check.message.find("the tool at X 560.000 Y 0.000 Z 250.000 mm"), std::string::npos) << check.message;
  EXPECT_NE(check.message.find("then from rest (the full run passes there at "), std::string::npos) << check.message;
  double fastest = 0.0;
  BusRecorder bus(drives_->attach());
  const auto started = executor_->start_at(9, false);
  ASSERT_TRUE(started.ok) << started.message;
  const ExecutorSnapshot end = nurbsd::daemon::test::poll_until(
      *executor_,
      [&](const ExecutorSnapshot& x) {
        if (x.line == 9) fastest = std::max(fastest, x.feed_mm_s);
        return x.finished || !x.fault.empty();
      },
      60s);
  ASSERT_EQ(end.fault, "");
  std::this_thread::sleep_for(50ms);
  const std::vector<Counts> sent = targets(bus.cycles());
  const std::size_t corner = first_at(sent, counts_at(60, 0, 0, 0, 90, 0));
  ASSERT_LT(corner, sent.size()) << "the approach did not end at line 9's programmed start";
  // Line 9 from the corner to Y 40 on X = 560 (the drives' 0.001 deg resolution: ~0.02 mm), then line 10.
  double off_line = 0.0;
  for (std::size_t i = corner; i < sent.size(); ++i) {
    const Eigen::Vector3d p = tool_point(sent[i]);
    if (p.y() < 39.9) off_line = std::max(off_line, std::hypot(p.x() - 560.0, p.z() - 250.0));
  }
  EXPECT_LT(off_line, 0.05) << "mm off the programmed line 9";
  EXPECT_LT((tool_point(sent.back()) - Eigen::Vector3d(500, 40, 250)).norm(), 0.05);
  EXPECT_LE(fastest, 50.0 + 1e-6) << "$VEL.CP of line 8";
  EXPECT_GT(fastest, 40.0);
}

}  // namespace
