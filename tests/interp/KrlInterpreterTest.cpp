// The KRL subset: every accepted statement with hand-computed blocks, every error class with file,
// line, column and message, and KUKA's A B C convention against Eigen's angle-axis product.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "interp/krl/KrlInterpreter.hpp"
#include "interp/krl/KukaFrame.hpp"

namespace nurbsd::interp::krl {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

std::vector<RobotBlock> run(const std::string& text) {
  std::istringstream in(text);
  KrlInterpreter krl(in, "test.src");
  std::vector<RobotBlock> out;
  while (auto b = krl.next_block()) out.push_back(std::move(*b));
  return out;
}

// Body lines wrapped in DEF t() ... END: the body starts on line 2.
std::vector<RobotBlock> body(const std::string& lines) { return run("DEF t()\n" + lines + "END\n"); }

void expect_error(const std::string& text, int line, int column, const std::string& message) {
  std::istringstream in(text);
  KrlInterpreter krl(in, "test.src");
  try {
    while (krl.next_block()) {
    }
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const ProgramError& e) {
    EXPECT_EQ(e.where().file_name(), "test.src");
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_EQ(e.where().column, column) << e.what();
    EXPECT_EQ(e.message(), message);
    // Rethrown on the next call, never resumed.
    EXPECT_THROW(krl.next_block(), ProgramError);
  }
}
void expect_body_error(const std::string& lines, int line, int column, const std::string& message) {
  expect_error("DEF t()\n" + lines + "END\n", line, column, message);
}

Eigen::Matrix3d zyx(double a, double b, double c) {
  return (Eigen::AngleAxisd(a * deg, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(b * deg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(c * deg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

const std::string kStart = "PTP {X 500, Y 0, Z 400, A 0, B 90, C 0}\n$VEL.CP = 0.25\n";  // 2 lines

TEST(KukaFrame, AbcIsZThenYThenX) {
  // An independent closed form: A = 90 about Z alone sends x to y.
  const Eigen::Isometry3d f = frame_from_xyzabc(1, 2, 3, 90, 0, 0);
  EXPECT_LT((f.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((f.translation() - Eigen::Vector3d(1, 2, 3)).norm(), 0.0 + 1e-15);
  // B = 90 about Y sends the tool Z onto base -X... and x onto -z.
  EXPECT_LT((frame_from_xyzabc(0, 0, 0, 0, 90, 0).linear() * Eigen::Vector3d::UnitX() + Eigen::Vector3d::UnitZ()).norm(),
            1e-15);
  for (double a : {-170.0, -30.0, 0.0, 45.0, 179.0})
    for (double b : {-89.0, -10.0, 0.0, 60.0, 89.0})
      for (double c : {-179.0, -90.0, 0.0, 15.0, 170.0}) {
        const Eigen::Matrix3d r = frame_from_xyzabc(0, 0, 0, a, b, c).linear();
        EXPECT_LT((r - zyx(a, b, c)).norm(), 1e-14);
        const Eigen::Vector3d back = abc_deg_of(r);
        EXPECT_NEAR(back.x(), a, 1e-9);
        EXPECT_NEAR(back.y(), b, 1e-9);
        EXPECT_NEAR(back.z(), c, 1e-9);
      }
  // Gimbal lock: only A - C... is determined at B = 90; the recovered angles give the same rotation.
  const Eigen::Matrix3d locked = zyx(30, 90, 20);
  const Eigen::Vector3d abc = abc_deg_of(locked);
  EXPECT_LT((zyx(abc.x(), abc.y(), abc.z()) - locked).norm(), 1e-9);
}

TEST(KrlInterpreter, HeaderCommentsDefEnd) {
  const auto blocks = run("&ACCESS RVP\n&REL 1\n; a comment\nDEF Weld( )  ; trailing\n\n  WAIT SEC 0.5\nEND\n; after\n");
  ASSERT_EQ(blocks.size(), 1u);
  const auto& w = std::get<WaitTime>(blocks[0].payload);
  EXPECT_EQ(w.seconds, 0.5);
  EXPECT_EQ(blocks[0].source.line, 6);
  EXPECT_EQ(blocks[0].source.column, 3);
  EXPECT_EQ(blocks[0].source.file_name(), "test.src");
}

TEST(KrlInterpreter, PtpJointTargetAndPartialJointTarget) {
  const auto b = body("$VEL_AXIS[1] = 50\n$ACC_AXIS[6] = 20\nPTP {A1 10, A2 -90, A3 90, A4 0, A5 45, A6 0}\n"
                      "PTP {A5 -30} C_DIS\n");
  ASSERT_EQ(b.size(), 2u);
  const auto& j = std::get<JointTarget>(std::get<PtpMove>(b[0].payload).target);
  EXPECT_EQ(j.deg, (std::array<double, 6>{10, -90, 90, 0, 45, 0}));
  EXPECT_EQ(b[0].modal.vel_axis_pct[0], 50);
  EXPECT_EQ(b[0].modal.vel_axis_pct[1], 100) << "unset axes run at 100 %";
  EXPECT_EQ(b[0].modal.acc_axis_pct[5], 20);
  EXPECT_FALSE(b[0].modal.approximated);
  const auto& j2 = std::get<JointTarget>(std::get<PtpMove>(b[1].payload).target);
  EXPECT_EQ(j2.deg, (std::array<double, 6>{10, -90, 90, 0, -30, 0})) << "the rest from the last target";
  EXPECT_TRUE(b[1].modal.approximated);
}

TEST(KrlInterpreter, PtpCartesianWithStatusAndTurn) {
  const auto b = body("PTP {X 500, Y -20, Z 400, A 10, B 80, C -5, S 'B110', T 'B110010'}\n");
  const auto& p = std::get<RobotPose>(std::get<PtpMove>(b[0].payload).target);
  EXPECT_LT((p.frame.translation() - Eigen::Vector3d(500, -20, 400)).norm(), 1e-12);
  EXPECT_LT((p.frame.linear() - zyx(10, 80, -5)).norm(), 1e-14);
  EXPECT_EQ(p.status, 6);
  EXPECT_EQ(p.turn, 50);
}

TEST(KrlInterpreter, DeclAndAssignmentOfEveryType) {
  const auto b = body(
      "DECL POS p1 = {X 1, Y 2, Z 3, A 4, B 5, C 6, S 2, T 10}\n"
      "DECL E6POS p2 = {E6POS: X 10, Y 20, Z 30, A 0, B 0, C 0, E1 0}\n"
      "DECL FRAME f\n"
      "f = {X 0, Y 0, Z 100, A 0, B 0, C 0}\n"
      "DECL AXIS home = {A1 0, A2 -90, A3 90, A4 0, A5 0, A6 0}\n"
      "DECL E6AXIS h2\n"
      "h2 = home\n"
      "h2.A1 = 25\n"
      "p2.Z = 35\n"
      "PTP h2\nPTP p1\nPTP p2\nPTP f\n");
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(std::get<JointTarget>(std::get<PtpMove>(b[0].payload).target).deg,
            (std::array<double, 6>{25, -90, 90, 0, 0, 0}));
  const auto& p1 = std::get<RobotPose>(std::get<PtpMove>(b[1].payload).target);
  EXPECT_LT((p1.frame.linear() - zyx(4, 5, 6)).norm(), 1e-14);
  EXPECT_EQ(p1.status, 2);
  EXPECT_EQ(p1.turn, 10);
  const auto& p2 = std::get<RobotPose>(std::get<PtpMove>(b[2].payload).target);
  EXPECT_LT((p2.frame.translation() - Eigen::Vector3d(10, 20, 35)).norm(), 1e-12);
  EXPECT_FALSE(p2.status);
  const auto& f = std::get<RobotPose>(std::get<PtpMove>(b[3].payload).target);
  EXPECT_LT((f.frame.translation() - Eigen::Vector3d(0, 0, 100)).norm(), 1e-12);
}

TEST(KrlInterpreter, SystemVariablesReachTheModalState) {
  const auto b = body(kStart +
                      "$ACC.CP = 2.5\n$VEL.ORI1 = 150\n$VEL.ORI2 = 300\n$APO.CDIS = 3\n"
                      "$TOOL = {X 0, Y 0, Z 120, A 0, B 0, C 0}\n$BASE = {X 800, Y 100, Z 0, A 90, B 0, C 0}\n"
                      "$ORI_TYPE = #CONSTANT\n$CIRC_TYPE = #PATH\nLIN {X 600} C_DIS\n"
                      "$ORI_TYPE = #VAR\nLIN {X 610}\n$ORI_TYPE = #Z_POSE\nLIN {X 620}\n$ORI_TYPE = #Z_POSE_NO_SPIN\n"
                      "LIN {X 630}\n$ORI_TYPE = #X_TANGENT_POSE\nLIN {X 640}\n$ORI_TYPE = #FIXED_ORIENT\nLIN {X 650}\n"
                      "$ORI_TYPE = #FULL_POSE\n$BASE = $NULLFRAME\nLIN {X 660}\n");
  ASSERT_EQ(b.size(), 8u);
  const RobotModal& m = b[1].modal;
  EXPECT_EQ(*m.vel_cp_mm_s, 250.0) << "m/s to mm/s";
  EXPECT_EQ(*m.acc_cp_mm_s2, 2500.0);
  EXPECT_EQ(*m.vel_ori1_deg_s, 150.0);
  EXPECT_EQ(*m.vel_ori2_deg_s, 300.0);
  EXPECT_EQ(m.apo_cdis_mm, 3.0);
  EXPECT_TRUE(m.approximated);
  EXPECT_LT((m.tool.translation() - Eigen::Vector3d(0, 0, 120)).norm(), 1e-12);
  EXPECT_LT((m.base.linear() - zyx(90, 0, 0)).norm(), 1e-15);
  EXPECT_EQ(m.circ_type, CircType::path);
  using M = planner::OrientationMode;
  EXPECT_EQ(b[0].modal.orientation, M::full_pose) << "KUKA's default is #VAR";
  const M expected[] = {M::fixed_orient, M::full_pose, M::z_pose, M::z_pose_no_spin, M::x_tangent_pose, M::fixed_orient, M::full_pose};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(b[i + 1].modal.orientation, expected[i]) << i;
  EXPECT_FALSE(b[2].modal.approximated);
  EXPECT_TRUE(b[7].modal.base.isApprox(Eigen::Isometry3d::Identity()));
  // Partial LIN targets keep the rest of the last target: Y 0 Z 400, B 90.
  const auto& last = std::get<LinMove>(b[7].payload).target;
  EXPECT_LT((last.frame.translation() - Eigen::Vector3d(660, 0, 400)).norm(), 1e-12);
  EXPECT_LT((last.frame.linear() - zyx(0, 90, 0)).norm(), 1e-15);
}

TEST(KrlInterpreter, CircWithAndWithoutAngle) {
  const auto b = body(kStart + "CIRC {X 550, Y 50}, {X 600, Y 0}\nCIRC {X 550, Y -50}, {X 500, Y 0}, CA 270 C_DIS\n");
  ASSERT_EQ(b.size(), 3u);
  const auto& c1 = std::get<CircMove>(b[1].payload);
  EXPECT_LT((c1.aux.frame.translation() - Eigen::Vector3d(550, 50, 400)).norm(), 1e-12);
  EXPECT_LT((c1.target.frame.translation() - Eigen::Vector3d(600, 0, 400)).norm(), 1e-12);
  // Partial points take the rest from the start (Y 0 Z 400), not the target from the auxiliary point.
  const auto c3 = std::get<CircMove>(body(kStart + "CIRC {X 550, Y 50}, {X 600}\n")[1].payload);
  EXPECT_LT((c3.target.frame.translation() - Eigen::Vector3d(600, 0, 400)).norm(), 1e-12);
  EXPECT_FALSE(c1.angle_deg);
  const auto& c2 = std::get<CircMove>(b[2].payload);
  EXPECT_EQ(*c2.angle_deg, 270.0);
  EXPECT_TRUE(b[2].modal.approximated);
  EXPECT_EQ(b[2].source.line, 5);
  EXPECT_EQ(b[2].source.column, 1);
}

TEST(KrlInterpreter, SplineBlockKeepsItsPointsInOrder) {
  const auto b = body(kStart + "SPLINE\n  SPL {X 520, Y 10}\n  $VEL.CP = 0.1\n  SLIN {X 540}\n"
                               "  SCIRC {X 550, Y 20}, {X 560, Y 10}, CA 90\n  SPL {X 580}\nENDSPLINE C_DIS\nLIN {Z 300}\n");
  ASSERT_EQ(b.size(), 3u);
  const auto& s = std::get<SplineMove>(b[1].payload);
  ASSERT_EQ(s.points.size(), 4u);
  EXPECT_EQ(s.points[0].kind, SplineSegmentKind::spl);
  EXPECT_EQ(s.points[1].kind, SplineSegmentKind::slin);
  EXPECT_EQ(s.points[2].kind, SplineSegmentKind::scirc);
  EXPECT_LT((s.points[2].aux->frame.translation() - Eigen::Vector3d(550, 20, 400)).norm(), 1e-12);
  EXPECT_EQ(*s.points[2].angle_deg, 90.0);
  EXPECT_LT((s.points[1].target.frame.translation() - Eigen::Vector3d(540, 10, 400)).norm(), 1e-12);
  EXPECT_EQ(s.points[3].source.line, 9);
  EXPECT_EQ(s.points[3].source.column, 3);
  EXPECT_EQ(b[1].source.line, 4);
  EXPECT_TRUE(b[1].modal.approximated);
  EXPECT_EQ(*b[1].modal.vel_cp_mm_s, 100.0) << "settings inside the spline apply to it";
  EXPECT_LT((std::get<LinMove>(b[2].payload).target.frame.translation() - Eigen::Vector3d(580, 10, 300)).norm(), 1e-12);
}

TEST(KrlInterpreter, NurbsExtensionStatement) {
  const auto b = body(kStart +
                      "NURBS DEGREE 2\n  NCP {X 500, Y 0, Z 400}\n  NCP {X 550, Y 50, Z 400} W 0.7071067811865476\n"
                      "  NCP {X 600, Y 0, Z 400, A 30, B 90, C 0}\n  KNOTS 0, 0, 0\n  KNOTS 1, 1, 1\nENDNURBS\n"
                      "LIN {Z 350}\n");
  ASSERT_EQ(b.size(), 3u);
  const auto& n = std::get<NurbsPoseMove>(b[1].payload);
  EXPECT_EQ(n.degree, 2);
  ASSERT_EQ(n.control_points.size(), 3u);
  EXPECT_EQ(n.weights, (std::vector<double>{1, 0.7071067811865476, 1}));
  EXPECT_EQ(n.knots, (std::vector<double>{0, 0, 0, 1, 1, 1}));
  EXPECT_LT((n.target_orientation->toRotationMatrix() - zyx(30, 90, 0)).norm(), 1e-14);
  const auto& next = std::get<LinMove>(b[2].payload).target;
  EXPECT_LT((next.frame.translation() - Eigen::Vector3d(600, 0, 350)).norm(), 1e-12) << "starts where the curve ends";
  EXPECT_LT((next.frame.linear() - zyx(30, 90, 0)).norm(), 1e-14);
}

TEST(KrlInterpreterError, ProgramFrame) {
  expect_error("", 1, 1, "the program is empty: it must be DEF name() ... END");
  expect_error("PTP {A1 0}\n", 1, 1, "the program must begin with DEF name(), found 'PTP'");
  expect_error("DEF t(x: IN)\nEND\n", 1, 7, "program parameters are not supported: DEF name()");
  expect_error("DEF t()\nWAIT SEC 1\n", 2, 1, "missing END of DEF T()");
  expect_error("DEF t()\nEND\nDEF sub()\nEND\n", 3, 1, "local subroutines (a second DEF) are not supported");
  expect_error("DEF t()\nEND\nPTP {A1 0}\n", 3, 1, "statement after END");
  expect_error("DEF t()\n&ACCESS RV\nEND\n", 2, 1, "& header lines must come before DEF");
  expect_error("DEF t()\n  PTP @\nEND\n", 2, 7, "unexpected character '@'");
}

TEST(KrlInterpreterError, OutsideTheSubset) {
  expect_body_error("BAS(#INITMOV, 0)\n", 2, 1, "calls (BAS(...)) are not supported");
  expect_body_error("  $OUT[3] = TRUE\n", 2, 3, "system variable $OUT is not supported");
  expect_body_error("IF $IN[1] THEN\n", 2, 1, "IF is not supported: KRL control flow is outside the subset");
  expect_body_error("FOR i = 1 TO 3\n", 2, 1, "FOR is not supported: KRL control flow is outside the subset");
  expect_body_error("LOOP\n", 2, 1, "LOOP is not supported: KRL control flow is outside the subset");
  expect_body_error("WAIT FOR $IN[1]\n", 2, 6, "WAIT FOR (conditions) is not supported: only WAIT SEC t");
  expect_body_error("HALT\n", 2, 1, "HALT is not supported: KRL control flow is outside the subset");
  expect_body_error("FOO 1\n", 2, 1, "unknown statement 'FOO'");
  expect_body_error("$VEL.JOINT = 1\n", 2, 1, "system variable $VEL.JOINT is not supported");
  expect_body_error("DECL INT i = 1\n", 2, 6, "DECL of INT is not supported: POS, E6POS, FRAME, AXIS or E6AXIS");
  expect_body_error("DECL POS p[3]\n", 2, 11, "arrays are not supported");
  expect_body_error("POS p\n", 2, 1, "declare POS variables with DECL POS name");
  expect_body_error("PTP {A1 0, A2 0, A3 0, A4 0, A5 0, A6 0} C_PTP\n", 2, 42,
                    "C_PTP approximation is not supported: use C_DIS with $APO.CDIS");
  expect_body_error("$ORI_TYPE = #JOINT\n", 2, 13,
                    "$ORI_TYPE #JOINT is not supported: #CONSTANT, #VAR, #FIXED_ORIENT, #Z_POSE, #Z_POSE_NO_SPIN, "
                    "#FULL_POSE or #X_TANGENT_POSE");
  expect_body_error("$CIRC_TYPE = #WORLD\n", 2, 14, "$CIRC_TYPE #WORLD is not #BASE or #PATH");
  expect_body_error("$ORI_TYPE = #VAR C_DIS\n", 2, 18, "unexpected 'C_DIS' after the assignment");
  expect_body_error("SPL {X 1}\n", 2, 1, "SPL outside SPLINE ... ENDSPLINE");
  expect_body_error("ENDSPLINE\n", 2, 1, "ENDSPLINE without SPLINE");
  expect_body_error("KNOTS 0, 1\n", 2, 1, "KNOTS outside NURBS ... ENDNURBS");
}

TEST(KrlInterpreterError, Values) {
  expect_body_error("$VEL.CP = 0\n", 2, 11, "$VEL.CP must be > 0");
  expect_body_error("$VEL.CP = speed\n", 2, 11,
                    "expected a speed in m/s as a number: expressions and variables are not supported here");
  expect_body_error("$VEL_AXIS[7] = 50\n", 2, 11, "$VEL_AXIS index must be 1..6");
  expect_body_error("$ACC_AXIS[2] = 150\n", 2, 16, "$ACC_AXIS[2] must be in (0, 100] percent");
  expect_body_error("$APO.CDIS = -1\n", 2, 13, "$APO.CDIS must be >= 0 mm");
  expect_body_error("$TOOL = {X 0, Y 0, Z 10}\n", 2, 9, "$TOOL needs all of X Y Z A B C");
  expect_body_error("DECL FRAME f = {X 1, S 2}\n", 2, 22, "a FRAME has no S and T");
  expect_body_error("DECL AXIS a = {A1 0, X 1}\n", 2, 22, "component X does not belong to AXIS");
  expect_body_error("DECL POS p = {X 1, Q 2}\n", 2, 20, "unknown component 'Q'");
  expect_body_error("DECL E6POS p = {X 1, E1 5}\n", 2, 22, "external axis E1 is not supported: this machine has none");
  expect_body_error("DECL POS p = {X 1, S 300}\n", 2, 20, "S must be an integer 0..255");
  expect_body_error("DECL POS p\nDECL POS p\n", 3, 10, "P is declared twice");
  expect_body_error("PTP q\n", 2, 5, "unknown variable 'Q'");
  expect_body_error("DECL AXIS a\n$VEL.CP = 1\nLIN a\n", 4, 5, "A is of type AXIS, expected POS");
  expect_body_error("DECL POS p = {X 1}\np.A1 = 3\n", 3, 1, "POS has no component A1");
  expect_body_error("DECL POS p = {POS: A1 1}\n", 2, 20, "component A1 does not belong to POS");
  expect_body_error("PTP {X 1}\n", 2, 5, "a partial Cartesian target needs a complete Cartesian target before it");
  expect_body_error("PTP {A1 1}\n", 2, 5, "a partial AXIS target needs a joint target before it");
  expect_body_error("WAIT SEC -1\n", 2, 10, "WAIT SEC needs a time >= 0 s");
  expect_body_error("PTP {A1 0, A2 0, A3 0, A4 0, A5 0, A6 0} 5\n", 2, 42, "unexpected '5' after the PTP target");
  expect_body_error("DECL POS p = {X 1\n", 2, 18, "expected ',' or '}' at the end of the line");
  expect_body_error("$VEL.CP =\n", 2, 10, "expected a speed in m/s at the end of the line");
  expect_body_error("$VEL_AXIS[\n", 2, 11, "expected the axis number at the end of the line");
  expect_body_error("WAIT SEC ; soon\n", 2, 9, "expected the time in s at the end of the line");
}

TEST(KrlInterpreterError, Motions) {
  expect_body_error("LIN {X 1, Y 2, Z 3, A 0, B 0, C 0}\n", 2, 1, "LIN needs $VEL.CP (set it before the first path motion)");
  expect_body_error("$VEL.CP = 1\nPTP {A1 0, A2 -90, A3 90, A4 0, A5 0, A6 0}\nCIRC {X 1}, {X 2}\n", 4, 1,
                    "CIRC needs a Cartesian position before it (a Cartesian PTP or LIN)");
  expect_body_error(kStart + "CIRC {X 550, Y 50} {X 600}\n", 4, 20, "expected ',' and the target, found '{'");
  expect_body_error(kStart + "CIRC {X 550, Y 50}, {X 600}, CX 3\n", 4, 30, "expected CA angle after the target");
  expect_body_error(kStart + "CIRC {X 550, Y 50}, {X 600}, CA 0\n", 4, 30, "CA 0 is not a circle");
  expect_body_error(kStart + "CIRC {X 550, Y 50}, {X 600}, CA 1E300\n", 4, 30, "CA must be within +-3600 degrees");
  expect_body_error(kStart + "SPLINE\nLIN {X 1}\nENDSPLINE\n", 5, 1,
                    "only SPL, SLIN, SCIRC and system variable assignments may stand in a SPLINE, found 'LIN'");
  expect_body_error(kStart + "SPLINE\nENDSPLINE\n", 5, 1, "SPLINE without points");
  expect_error("DEF t()\n" + kStart + "SPLINE\n  SPL {X 510}\n", 4, 1, "SPLINE without ENDSPLINE");
  expect_body_error(kStart + "NURBS DEGREE 7\n", 4, 14, "the NURBS degree must be an integer in 1..5");
  expect_body_error(kStart + "NURBS DEGREE 1\nNCP {X 501, Y 0, Z 400}\n", 5, 5,
                    "the first control point must be the current position X500.0000 Y0.0000 Z400.0000");
  expect_body_error(kStart + "NURBS DEGREE 1\nNCP {X 500, Y 0, Z 400} W 0\n", 5, 27, "a NURBS weight must be > 0");
  expect_body_error(kStart + "NURBS DEGREE 1\nNCP {X 500, Y 0, Z 400, A 1, B 2, C 3}\nNCP {X 600, Y 0, Z 400}\n", 6, 1,
                    "only the last control pose may give A B C");
  expect_body_error(kStart + "NURBS DEGREE 1\nNCP {X 500, Y 0, Z 400, A 1}\n", 5, 5, "a control pose gives all of A B C or none");
  expect_body_error(kStart + "NURBS DEGREE 1\nNCP {X 500, Y 0}\n", 5, 5, "a control pose needs X, Y and Z");
  expect_body_error(kStart + "NURBS DEGREE 1\nNCP {X 500, Y 0, Z 400}\nKNOTS 0, 1\nNCP {X 600, Y 0, Z 400}\n", 7, 1,
                    "NCP after KNOTS: give every control pose first");
  expect_body_error(kStart + "NURBS DEGREE 1\nPTP {A1 0}\n", 5, 1,
                    "only NCP, KNOTS and ENDNURBS may stand in a NURBS block, found 'PTP'");
  expect_body_error(kStart + "NURBS DEGREE 1\nNCP {X 500, Y 0, Z 400}\nNCP {X 600, Y 0, Z 400}\nKNOTS 0, 0, 1\nENDNURBS\n", 8, 1,
                    "NURBS: 3 knots, expected 4 (2 control points + order 2)");
}

}  // namespace
}  // namespace nurbsd::interp::krl
