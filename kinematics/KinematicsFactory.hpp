#pragma once
// Builds a machine's kinematics from its machine file (machines/NAME.toml): `kind`, the
// [kinematics] table and the [[joints]] array. Every error names the file, the key and what was
// expected (file:line:col where the key exists).
#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "kinematics/Kinematics.hpp"

namespace nurbsd::kinematics {

class MachineFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MachineKinematics {
  std::string name;  // the machine's `name`
  std::string kind;  // "gantry_xyz" | "serial_6r"
  std::unique_ptr<Kinematics> kinematics;
  // Tool orientation in the base frame for programs that give a position only (G-code XYZ).
  Eigen::Quaterniond tool_orientation = Eigen::Quaterniond::Identity();
};

// Throws MachineFileError.
MachineKinematics load_kinematics(const std::filesystem::path& machine_file);
// The same from text; `source` names it in errors and anchors relative paths (the URDF).
MachineKinematics parse_kinematics(std::string_view toml_text, const std::filesystem::path& source);

}  // namespace nurbsd::kinematics
