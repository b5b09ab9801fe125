#pragma once
// A machine's kinematics as the layers above use it: the model (gantry or 6R) and the tool
// orientation of programs that give a position only. Built from typed data (tools/machine-file
// reads the machine file); nothing here reads a file of its own but a robot's URDF.
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "kinematics/Kinematics.hpp"

namespace nurbsd::kinematics {

struct MachineKinematics {
  std::string name;  // the machine's `name` and `kind` ("gantry_xyz" | "serial_6r"), for messages
  std::string kind;
  std::unique_ptr<Kinematics> kinematics;
  // Tool orientation in the base frame for programs that give a position only (G-code XYZ).
  Eigen::Quaterniond tool_orientation = Eigen::Quaterniond::Identity();
};

}  // namespace nurbsd::kinematics
