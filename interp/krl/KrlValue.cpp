#include "interp/krl/KrlValue.hpp"

#include "interp/krl/KukaFrame.hpp"

namespace nurbsd::interp::krl {

using Type = KrlValue::Type;

const char* type_name(Type t) {
  switch (t) {
    case Type::pos: return "POS";
    case Type::e6pos: return "E6POS";
    case Type::frame: return "FRAME";
    case Type::axis: return "AXIS";
    case Type::e6axis: return "E6AXIS";
  }
  return "?";
}

std::optional<Type> type_of(const std::string& name) {
  if (name == "POS") return Type::pos;
  if (name == "E6POS") return Type::e6pos;
  if (name == "FRAME") return Type::frame;
  if (name == "AXIS") return Type::axis;
  if (name == "E6AXIS") return Type::e6axis;
  return std::nullopt;
}

bool is_axis(Type t) { return t == Type::axis || t == Type::e6axis; }

bool compatible(Type to, Type from) { return is_axis(to) == is_axis(from); }

Eigen::Isometry3d frame_of(const KrlValue& v) {
  return frame_from_xyzabc(*v.values[0], *v.values[1], *v.values[2], *v.values[3], *v.values[4], *v.values[5]);
}

}  // namespace nurbsd::interp::krl
