// A machine file's kinematics (tools/machine-file/KinematicsReader): the shipped machines, and
// every error naming the file, the key and what was expected.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include "kinematics/DampedLeastSquaresIk.hpp"
#include "kinematics/GantryXyz.hpp"
#include "kinematics/OpwKinematics.hpp"
#include "tests/kinematics/KinematicsTestSupport.hpp"
#include "tools/machine-file/MachineFile.hpp"

namespace nurbsd::kinematics {
namespace {

using machine::MachineFileError;
using test::machine_path;

MachineKinematics load_kinematics(const std::string& file) { return machine::load_machine_kinematics(file); }
MachineKinematics parse_kinematics(const std::string& text, const std::string& source) {
  return machine::parse_machine_kinematics(text, source);
}

Eigen::Vector3d g54_of(const std::string& file) {
  const toml::table t = toml::parse_file(machine_path(file));
  const toml::array& g = *t["work_offsets"]["G54"].as_array();
  return {*g[0].value<double>(), *g[1].value<double>(), *g[2].value<double>()};
}

TEST(MachineKinematics, LoadsTheShippedMachines) {
  const MachineKinematics kr6 = load_kinematics(machine_path("kr6r900.toml"));
  EXPECT_EQ(kr6.name, "kr6r900");
  ASSERT_NE(dynamic_cast<const OpwKinematics*>(kr6.kinematics.get()), nullptr);
  EXPECT_NEAR(kr6.kinematics->joints()[1].max_accel, 1000 * M_PI / 180, 1e-12);
  EXPECT_NEAR(kr6.kinematics->joints()[1].max_velocity, 300 * M_PI / 180, 1e-12);

  const MachineKinematics ur5 = load_kinematics(machine_path("ur5.toml"));
  EXPECT_NE(dynamic_cast<const DampedLeastSquaresIk*>(ur5.kinematics.get()), nullptr);

  const MachineKinematics gantry = load_kinematics(machine_path("gantry-xyz.toml"));
  EXPECT_EQ(gantry.kind, "gantry_xyz");
  ASSERT_EQ(gantry.kinematics->joint_count(), 4);
  EXPECT_EQ(gantry.kinematics->joints()[2].name, "Y2");
  EXPECT_EQ(gantry.kinematics->cartesian_dof(), 3);
}

// X, Y -250..+250 and Z -50..+50 mm in G54 coordinates fit the gantry's travel.
TEST(MachineKinematics, GantryWorkVolumeFitsTheTravel) {
  const MachineKinematics gantry = load_kinematics(machine_path("gantry-xyz.toml"));
  const Eigen::Vector3d g54 = g54_of("gantry-xyz.toml");
  for (const double x : {-250.0, 250.0})
    for (const double y : {-250.0, 250.0})
      for (const double z : {-50.0, 50.0}) {
        Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
        p.translation() = g54 + Eigen::Vector3d(x, y, z);
        JointVector q;
        const IkResult r = gantry.kinematics->inverse(p, JointVector::Zero(4), q);
        EXPECT_TRUE(r) << x << ' ' << y << ' ' << z << ": " << describe(r, *gantry.kinematics);
        EXPECT_DOUBLE_EQ(q[1], 600.0 - q[2]);  // the two Y motors in step
      }
}

// A program within 150 mm of the KR6's G54 in X and Y and 100 mm in Z, tool pointing down, is
// reachable: a serpentine over the box, each point seeded by the last, never fails.
TEST(MachineKinematics, Kr6WorkBoxIsReachableWithTheToolDown) {
  const MachineKinematics kr6 = load_kinematics(machine_path("kr6r900.toml"));
  const Eigen::Vector3d g54 = g54_of("kr6r900.toml");
  EXPECT_TRUE((kr6.tool_orientation * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ()));
  JointVector seed(6);
  seed << 0, -M_PI / 2, M_PI / 2, 0, M_PI / 2, 0;  // arm up and forward, flange down
  int points = 0;
  for (int iz = 0; iz <= 4; ++iz)
    for (int iy = 0; iy <= 6; ++iy)
      for (int k = 0; k <= 6; ++k) {
        const int ix = (iy % 2 == 0) ? k : 6 - k;
        Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
        p.linear() = kr6.tool_orientation.toRotationMatrix();
        p.translation() = g54 + Eigen::Vector3d(-150 + 50 * ix, -150 + 50 * iy, -100 + 50 * iz);
        JointVector q;
        const IkResult r = kr6.kinematics->inverse(p, seed, q);
        ASSERT_TRUE(r) << p.translation().transpose() << ": " << describe(r, *kr6.kinematics);
        seed = q;
        ++points;
      }
  EXPECT_EQ(points, 5 * 7 * 7);
}

std::string error_of(const std::string& toml_text) {
  try {
    parse_kinematics(toml_text, machine_path("test-machine.toml"));
  } catch (const MachineFileError& e) {
    return e.what();
  }
  return "no error";
}

const char* kGantry = R"(name = "g"
kind = "gantry_xyz"
[kinematics]
[[joints]]
name = "X"
axis = "X"
min = 0
max = 100
max_velocity = 10
max_accel = 100
[[joints]]
name = "Y"
axis = "Y"
min = 0
max = 100
max_velocity = 10
max_accel = 100
[[joints]]
name = "Z"
axis = "%s"
min = 0
max = 100
max_velocity = 10
%s
)";

std::string gantry(const char* z_axis, const char* z_accel) {
  char buf[2048];
  std::snprintf(buf, sizeof buf, kGantry, z_axis, z_accel);
  return buf;
}

std::string kr6_with(const std::string& kinematics, const std::string& joint1) {
  std::string s = "name = \"r\"\nkind = \"serial_6r\"\n[kinematics]\n" + kinematics + "\n[[joints]]\n" + joint1 + "\n";
  for (const char* name : {"joint_a2", "joint_a3", "joint_a4", "joint_a5", "joint_a6"})
    s += std::string("[[joints]]\nname = \"") + name + "\"\nmax_accel = 1000\n";
  return s;
}

const std::string kKr6Kinematics =
    "urdf = \"kr6r900.urdf\"\nbase_link = \"base_link\"\ntool_link = \"tool0\"\nsolver = \"opw\"";

void expect_has(const std::string& message, const std::string& needle) {
  EXPECT_NE(message.find(needle), std::string::npos) << "message: " << message << "\nwanted: " << needle;
}

TEST(MachineKinematics, ErrorsNameTheFileAndTheKey) {
  EXPECT_EQ(error_of(gantry("Z", "max_accel = 100")), "no error");
  expect_has(error_of(gantry("Z", "")), "test-machine.toml:");
  expect_has(error_of(gantry("Z", "")), "[[joints]][2].max_accel: missing; expected the acceleration limit (mm/s^2)");
  expect_has(error_of(gantry("W", "max_accel = 100")), "test-machine.toml:20:8: [[joints]][2].axis: expected \"X\", \"Y\" or \"Z\"");
  expect_has(error_of(gantry("Y", "max_accel = 100")), "axis Z needs one or two motors");
  expect_has(error_of(gantry("Z", "max_accel = -1")), "[[joints]][2].max_accel: expected the acceleration limit (mm/s^2) greater than 0");
  expect_has(error_of("name = \"x\"\nkind = \"delta\"\n"), "test-machine.toml:2:8: kind: expected \"gantry_xyz\" or \"serial_6r\", got \"delta\"");
  expect_has(error_of("kind = \"gantry_xyz\"\n"), "name: missing");
  expect_has(error_of("name = \"x\"\nkind = [\n"), "test-machine.toml:2:");

  EXPECT_EQ(error_of(kr6_with(kKr6Kinematics, "name = \"joint_a1\"\nmax_accel = 1000\nmax = 160")), "no error");
  expect_has(error_of(kr6_with(kKr6Kinematics, "name = \"a1\"\nmax_accel = 1000")),
             "[[joints]][0].name: expected \"joint_a1\" (joint 1 of the URDF chain), got \"a1\"");
  expect_has(error_of(kr6_with(kKr6Kinematics, "name = \"joint_a1\"")), "[[joints]][0].max_accel: missing");
  expect_has(error_of(kr6_with(kKr6Kinematics, "name = \"joint_a1\"\nmax_accel = 1000\nmax = 175")),
             "[[joints]][0].max: may only tighten the URDF's limit of 170");
  expect_has(error_of(kr6_with(kKr6Kinematics, "name = \"joint_a1\"\nmax_accel = 1000\nmax_velocity = 400")),
             "[[joints]][0].max_velocity: may only tighten");
  expect_has(error_of(kr6_with("urdf = \"nope.urdf\"\nbase_link = \"base_link\"\ntool_link = \"tool0\"\nsolver = \"opw\"",
                               "name = \"joint_a1\"\nmax_accel = 1000")),
             "[kinematics].urdf: ");
  expect_has(error_of(kr6_with("urdf = \"kr6r900.urdf\"\nbase_link = \"base_link\"\ntool_link = \"tool9\"\nsolver = \"opw\"",
                               "name = \"joint_a1\"\nmax_accel = 1000")),
             "no link named 'tool9' (tool_link)");
  expect_has(error_of(kr6_with("urdf = \"kr6r900.urdf\"\nbase_link = \"base_link\"\ntool_link = \"tool0\"",
                               "name = \"joint_a1\"\nmax_accel = 1000")),
             "[kinematics].solver: missing; expected \"opw\" or \"dls\"");
}

// A tool 100 mm out along the flange's z (forward at q = 0) and 30 mm off it along the flange's x
// (down at q = 0), turned 90 deg about z.
TEST(MachineKinematics, ToolFrameIsAppendedToTheFlange) {
  const MachineKinematics m =
      parse_kinematics(kr6_with(kKr6Kinematics + "\ntool_xyz_mm = [30, 0, 100]\ntool_rpy_deg = [0, 0, 90]",
                                "name = \"joint_a1\"\nmax_accel = 1000"),
                       machine_path("test-machine.toml"));
  const Eigen::Isometry3d zero = m.kinematics->forward(JointVector::Zero(6));
  EXPECT_TRUE(zero.translation().isApprox(Eigen::Vector3d(1080, 0, 405), 1e-12));
  const Eigen::Isometry3d flange = test::kr6().forward(JointVector::Zero(6));
  EXPECT_TRUE(zero.linear().col(0).isApprox(flange.linear().col(1), 1e-12));
  // The OPW solver still inverts the longer chain.
  const JointVector q = test::joints6(0.3, -1.1, 0.9, 0.5, 0.7, -0.2);
  JointVector got;
  ASSERT_TRUE(m.kinematics->inverse(m.kinematics->forward(q), q, got));
  EXPECT_LT((got - q).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(MachineKinematics, OpwOnANonOpwRobotNamesTheJoint) {
  std::string ur5 = "name = \"u\"\nkind = \"serial_6r\"\n[kinematics]\nurdf = \"ur5.urdf\"\nbase_link = \"world\"\n"
                    "tool_link = \"tool0\"\nsolver = \"opw\"\n";
  for (const char* name : {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                           "wrist_2_joint", "wrist_3_joint"})
    ur5 += std::string("[[joints]]\nname = \"") + name + "\"\nmax_accel = 1000\n";
  expect_has(error_of(ur5), "[kinematics].solver: joint 'wrist_3_joint' does not fit the OPW form");
}

TEST(MachineKinematics, MissingFileIsAnError) {
  EXPECT_THROW(load_kinematics(machine_path("no-such-machine.toml")), MachineFileError);
}

}  // namespace
}  // namespace nurbsd::kinematics
