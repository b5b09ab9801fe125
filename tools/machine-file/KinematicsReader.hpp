#pragma once
// A machine file's kinematics: `kind`, the [kinematics] table and the [[joints]] array, read into
// the typed models of kinematics/ (GantryXyz, or a URDF chain with OPW or damped least squares).
#include <filesystem>
#include <string>

#include <toml++/toml.h>

#include "kinematics/MachineKinematics.hpp"

namespace nurbsd::machine {

// kind: "gantry_xyz" or "serial_6r" (anything else is refused at `kind`). Throws MachineFileError.
kinematics::MachineKinematics read_kinematics(const std::filesystem::path& file, const toml::table& root,
                                              const std::string& kind);

}  // namespace nurbsd::machine
