#include "interp/ProgramSource.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

#include "interp/GcodeInterpreter.hpp"
#include "interp/ProgramPathSource.hpp"
#include "interp/krl/KrlPathSource.hpp"

namespace nurbsd::interp {

ProgramKind program_kind(std::string_view file_name) {
  std::string ext = std::filesystem::path(file_name).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".src" ? ProgramKind::krl : ProgramKind::gcode;
}

struct ProgramSource::Gcode {
  GcodeInterpreter interpreter;
  ProgramPathSource source;
  Gcode(std::istream& in, const std::string& name, const InterpreterSettings& settings, const Eigen::Vector3d& start,
        const planner::MotionLimits& limits)
      : interpreter(in, name, settings), source(interpreter, start) {
    source.set_turn_limits(limits);
  }
};

struct ProgramSource::Krl {
  krl::KrlInterpreter interpreter;
  krl::KrlPathSource source;
  Krl(std::istream& in, const std::string& name, const krl::KrlRobot& robot) : interpreter(in, name), source(interpreter, robot) {}
};

namespace {

SourceLocation program_start(const std::string& file_name) {
  return {std::make_shared<const std::string>(file_name), 1, 1};
}

krl::KrlRobot krl_robot(const std::string& file_name, const ProgramMachine& machine, const Eigen::Vector3d& start) {
  const kinematics::Kinematics& k = *machine.kinematics->kinematics;
  if (k.cartesian_dof() != 6 || k.joint_count() != 6)
    throw ProgramError(program_start(file_name), "a KRL program (.src) runs on a 6R robot; machine '" +
                                                     machine.kinematics->name + "' is a " + machine.kinematics->kind);
  krl::KrlRobot robot{&k, machine.limits, kinematics::JointVector::Zero(6), machine.krl_first_line};
  if (machine.start_joints) {
    robot.start_joints = *machine.start_joints;
    return robot;
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = machine.kinematics->tool_orientation.toRotationMatrix();
  pose.translation() = start;
  const kinematics::JointVector zero = robot.start_joints;
  if (const kinematics::IkResult r = k.inverse(pose, zero, robot.start_joints); !r)
    throw ProgramError(program_start(file_name), "the robot cannot reach its start: " + kinematics::describe(r, k));
  return robot;
}

}  // namespace

ProgramSource::ProgramSource(std::istream& program, const std::string& file_name, const ProgramMachine& machine,
                             const Eigen::Vector3d& start_machine)
    : kind_(program_kind(file_name)) {
  if (kind_ == ProgramKind::krl)
    krl_ = std::make_unique<Krl>(program, file_name, krl_robot(file_name, machine, start_machine));
  else
    gcode_ = std::make_unique<Gcode>(program, file_name, *machine.interpreter, start_machine, machine.limits);
}

ProgramSource::~ProgramSource() = default;

std::optional<planner::PathItem> ProgramSource::next() { return krl_ ? krl_->source.next() : gcode_->source.next(); }

void ProgramSource::set_gcode_orientation(planner::OrientationMode mode, const Eigen::Quaterniond& tool) {
  if (gcode_) gcode_->source.set_orientation(mode, tool);
}

void ProgramSource::keep_stops(ProgramStops& stops) {
  if (gcode_) gcode_->source.keep_stops(stops);
}

std::size_t ProgramSource::blocks() const { return krl_ ? krl_->source.blocks() : gcode_->source.blocks(); }
std::size_t ProgramSource::moves() const { return krl_ ? krl_->source.moves() : gcode_->source.moves(); }

std::optional<std::map<int, double>> ProgramSource::persistent_parameters() const {
  if (!gcode_) return std::nullopt;
  return gcode_->interpreter.persistent_parameters();
}

std::optional<ToolTable> ProgramSource::tool_table() const {
  if (!gcode_) return std::nullopt;
  return gcode_->interpreter.tools();
}

ProgramCheck check_program_file(std::istream& program, const std::string& file_name, const InterpreterSettings& settings) {
  if (program_kind(file_name) == ProgramKind::gcode) return check_program(program, file_name, settings);
  krl::KrlInterpreter krl(program, file_name);
  return check_blocks(krl);
}

}  // namespace nurbsd::interp
