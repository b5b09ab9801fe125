#include "interp/WorkCoordinates.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace nurbsd::interp {

namespace {

Eigen::Matrix3d rotation_about_z(double degrees) {
  return Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

Eigen::Vector3d WorkCoordinates::read3(int first) const {
  return Eigen::Vector3d(parameters_->get(first), parameters_->get(first + 1), parameters_->get(first + 2)) * unit_mm_;
}

void WorkCoordinates::write3(int first, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) parameters_->set(first + i, v[i] / unit_mm_);
}

int WorkCoordinates::system() const {
  return std::clamp(static_cast<int>(std::lround(parameters_->get(parameter::system_number))), 1, parameter::systems);
}

void WorkCoordinates::select(int system) { parameters_->set(parameter::system_number, system); }

Eigen::Vector3d WorkCoordinates::origin(int system) const { return read3(parameter::system_base(system)); }

double WorkCoordinates::rotation_deg(int system) const {
  return parameters_->get(parameter::system_base(system) + parameter::rotation_slot);
}

void WorkCoordinates::set_origin(int system, const Eigen::Vector3d& origin) {
  write3(parameter::system_base(system), origin);
}

void WorkCoordinates::set_rotation(int system, double degrees) {
  parameters_->set(parameter::system_base(system) + parameter::rotation_slot, degrees);
}

bool WorkCoordinates::axis_offset_on() const { return parameters_->get(parameter::axis_offset_on) != 0.0; }

Eigen::Vector3d WorkCoordinates::stored_axis_offset() const { return read3(parameter::axis_offset); }

Eigen::Vector3d WorkCoordinates::axis_offset() const {
  return axis_offset_on() ? stored_axis_offset() : Eigen::Vector3d::Zero();
}

void WorkCoordinates::set_axis_offset(const Eigen::Vector3d& offset, bool on) {
  write3(parameter::axis_offset, offset);
  parameters_->set(parameter::axis_offset_on, on ? 1.0 : 0.0);
}

void WorkCoordinates::set_tool_offset(const Eigen::Vector3d& offset) { tool_offset_ = offset; }

Eigen::Vector3d WorkCoordinates::to_machine_in(int n, const Eigen::Vector3d& program) const {
  return rotation_about_z(rotation_deg(n)) * (program + axis_offset()) + origin(n) + tool_offset_;
}

Eigen::Vector3d WorkCoordinates::to_program_in(int n, const Eigen::Vector3d& machine) const {
  return rotation_about_z(-rotation_deg(n)) * (machine - origin(n) - tool_offset_) - axis_offset();
}

Eigen::Vector3d WorkCoordinates::to_program_direction_in(int n, const Eigen::Vector3d& machine) const {
  return rotation_about_z(-rotation_deg(n)) * machine;
}

Eigen::Vector3d WorkCoordinates::to_machine_direction_in(int n, const Eigen::Vector3d& program) const {
  return rotation_about_z(rotation_deg(n)) * program;
}

}  // namespace nurbsd::interp
