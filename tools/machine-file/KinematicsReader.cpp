#include "tools/machine-file/KinematicsReader.hpp"

#include <cmath>

#include "kinematics/DampedLeastSquaresIk.hpp"
#include "kinematics/GantryXyz.hpp"
#include "kinematics/OpwKinematics.hpp"
#include "kinematics/SerialChain.hpp"
#include "tools/machine-file/MachineTableReader.hpp"

namespace nurbsd::machine {

using kinematics::DampedLeastSquaresIk;
using kinematics::GantryMotor;
using kinematics::GantryXyz;
using kinematics::JointLimit;
using kinematics::JointType;
using kinematics::Kinematics;
using kinematics::OpwKinematics;
using kinematics::SerialChain;

namespace {

constexpr double kRadPerDeg = M_PI / 180.0;

Eigen::Matrix3d rpy_deg(const Eigen::Vector3d& rpy) {
  // URDF's convention: fixed-axis roll about x, then pitch about y, then yaw about z.
  return (Eigen::AngleAxisd(rpy.z() * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y() * kRadPerDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x() * kRadPerDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::string joint_where(size_t index) { return "[[joints]][" + std::to_string(index) + "]"; }

const toml::array& joints_array(const std::filesystem::path& file, const toml::table& root) {
  const toml::array* joints = root["joints"].as_array();
  MachineTableReader top(file, root, "");
  if (!joints || joints->empty()) top.fail("joints", "expected a [[joints]] table per joint or axis");
  for (size_t i = 0; i < joints->size(); ++i)
    if (!(*joints)[i].is_table()) top.fail("joints", "expected [[joints]] tables");
  return *joints;
}

std::unique_ptr<Kinematics> make_gantry(const std::filesystem::path& file, const toml::table& root) {
  const toml::array& joints = joints_array(file, root);
  std::vector<JointLimit> limits;
  std::vector<GantryMotor> motors;
  for (size_t i = 0; i < joints.size(); ++i) {
    MachineTableReader r(file, *joints[i].as_table(), joint_where(i));
    JointLimit limit;
    limit.name = r.string("name", "the axis or motor name (a string)");
    limit.type = JointType::linear;
    GantryMotor motor;
    const std::string axis = r.string("axis", "\"X\", \"Y\" or \"Z\"");
    if (axis == "X" || axis == "x") motor.axis = 0;
    else if (axis == "Y" || axis == "y") motor.axis = 1;
    else if (axis == "Z" || axis == "z") motor.axis = 2;
    else r.fail("axis", "expected \"X\", \"Y\" or \"Z\", got \"" + axis + "\"");
    motor.sign = r.number_or("sign", 1.0, "+1 or -1");
    if (motor.sign != 1.0 && motor.sign != -1.0) r.fail("sign", "expected +1 or -1");
    motor.offset = r.number_or("offset_mm", 0.0, "a number (mm)");
    limit.min = r.number("min", "the lower travel limit (mm)");
    limit.max = r.number("max", "the upper travel limit (mm)");
    if (!(limit.min < limit.max)) r.fail("max", "expected a value above min");
    limit.max_velocity = r.positive("max_velocity", "the speed limit (mm/s)");
    limit.max_accel = r.positive("max_accel", "the acceleration limit (mm/s^2)");
    if (r.has("max_jerk")) limit.max_jerk = r.positive("max_jerk", "the jerk limit (mm/s^3)");
    for (const JointLimit& other : limits)
      if (other.name == limit.name) r.fail("name", "\"" + limit.name + "\" is used by another joint");
    limits.push_back(std::move(limit));
    motors.push_back(motor);
  }
  try {
    return std::make_unique<GantryXyz>(std::move(limits), std::move(motors));
  } catch (const std::invalid_argument& e) {
    throw MachineFileError(file.string() + ": [[joints]]: " + e.what());
  }
}

std::unique_ptr<Kinematics> make_serial(const std::filesystem::path& file, const toml::table& root,
                                        Eigen::Quaterniond& tool_orientation) {
  const toml::table* kin = root["kinematics"].as_table();
  if (!kin) MachineTableReader(file, root, "").fail("kinematics", "missing; expected a [kinematics] table with urdf");
  MachineTableReader k(file, *kin, "[kinematics]");
  const std::string urdf = k.string("urdf", "the URDF file name (relative to the machine file)");
  const std::string base = k.string("base_link", "the chain's base link name");
  const std::string tool = k.string("tool_link", "the chain's tool link name");
  const std::string solver = k.string("solver", "\"opw\" or \"dls\"");
  if (solver != "opw" && solver != "dls") k.fail("solver", "expected \"opw\" or \"dls\", got \"" + solver + "\"");

  SerialChain chain;
  try {
    chain = SerialChain::from_urdf_file(file.parent_path() / urdf, base, tool);
  } catch (const std::exception& e) {
    k.fail("urdf", e.what());
  }
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  tcp.translation() = k.vector3_or("tool_xyz_mm", Eigen::Vector3d::Zero());
  tcp.linear() = rpy_deg(k.vector3_or("tool_rpy_deg", Eigen::Vector3d::Zero()));
  chain.append_tool(tcp);
  tool_orientation = Eigen::Quaterniond(rpy_deg(k.vector3_or("tool_orientation_rpy_deg", Eigen::Vector3d::Zero())));

  // [[joints]] name the URDF's joints in order and add what URDF lacks (acceleration); they may
  // tighten the URDF's travel and speed but never widen them.
  const toml::array& joints = joints_array(file, root);
  if (joints.size() != static_cast<size_t>(chain.size()))
    MachineTableReader(file, root, "").fail("joints", "expected " + std::to_string(chain.size()) +
                                                   " [[joints]], one per revolute joint of the URDF chain, got " +
                                                   std::to_string(joints.size()));
  for (size_t i = 0; i < joints.size(); ++i) {
    MachineTableReader r(file, *joints[i].as_table(), joint_where(i));
    JointLimit limit = chain.joints()[i].limit;
    const std::string name = r.string("name", "the URDF joint name \"" + limit.name + "\"");
    if (name != limit.name) r.fail("name", "expected \"" + limit.name + "\" (joint " + std::to_string(i + 1) +
                                             " of the URDF chain), got \"" + name + "\"");
    limit.max_accel = r.positive("max_accel", "the acceleration limit (deg/s^2)") * kRadPerDeg;
    auto tighten = [&](const char* key, double& value, bool upper) {
      if (!r.has(key)) return;
      const double v = r.number(key, "a number (deg)") * kRadPerDeg;
      if (upper ? v > value + 1e-12 : v < value - 1e-12)
        r.fail(key, "may only tighten the URDF's limit of " + std::to_string(value / kRadPerDeg) + " deg");
      value = v;
    };
    tighten("min", limit.min, false);
    tighten("max", limit.max, true);
    if (!(limit.min < limit.max)) r.fail("max", "expected a value above min");
    if (r.has("max_velocity")) {
      const double v = r.positive("max_velocity", "the speed limit (deg/s)") * kRadPerDeg;
      if (v > limit.max_velocity + 1e-12)
        r.fail("max_velocity", "may only tighten the URDF's limit of " +
                                   std::to_string(limit.max_velocity / kRadPerDeg) + " deg/s");
      limit.max_velocity = v;
    }
    if (!std::isfinite(limit.max_velocity))
      r.fail("max_velocity", "missing; the URDF gives no velocity limit for this joint (deg/s)");
    chain.set_limit(static_cast<int>(i), limit);
  }
  try {
    if (solver == "opw") return std::make_unique<OpwKinematics>(std::move(chain));
    return std::make_unique<DampedLeastSquaresIk>(std::move(chain));
  } catch (const std::invalid_argument& e) {
    k.fail("solver", e.what());
  }
}

}  // namespace

kinematics::MachineKinematics read_kinematics(const std::filesystem::path& file, const toml::table& root,
                                              const std::string& kind) {
  kinematics::MachineKinematics machine;
  machine.kind = kind;
  if (kind == "gantry_xyz") {
    machine.kinematics = make_gantry(file, root);
  } else if (kind == "serial_6r") {
    machine.kinematics = make_serial(file, root, machine.tool_orientation);
  } else {
    MachineTableReader(file, root, "").fail("kind", "expected \"gantry_xyz\" or \"serial_6r\", got \"" + kind + "\"");
  }
  return machine;
}

}  // namespace nurbsd::machine
