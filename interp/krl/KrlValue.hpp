#pragma once
// KRL's structure types (POS, E6POS, FRAME, AXIS, E6AXIS) and a value of one: the components given so far.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>

namespace nurbsd::interp::krl {

struct KrlValue {
  enum class Type { pos, e6pos, frame, axis, e6axis };
  Type type = Type::pos;
  std::array<std::optional<double>, 6> values;  // X Y Z A B C, or A1..A6
  std::optional<int> status, turn;
};

const char* type_name(KrlValue::Type t);
std::optional<KrlValue::Type> type_of(const std::string& name);
bool is_axis(KrlValue::Type t);
// One family can take the other's value: POS <-> E6POS <-> FRAME, AXIS <-> E6AXIS.
bool compatible(KrlValue::Type to, KrlValue::Type from);
// A complete Cartesian value as a frame.
Eigen::Isometry3d frame_of(const KrlValue& v);

}  // namespace nurbsd::interp::krl
