#pragma once
// Values in KRL statements: aggregates ({E6POS: X 1, Y 2}), $NULLFRAME and DECL'd variables, and the
// DECL and assignment statements that give those variables their values.

#include <map>
#include <optional>
#include <string>

#include "interp/krl/KrlTokenCursor.hpp"
#include "interp/krl/KrlValue.hpp"

namespace nurbsd::interp::krl {

class KrlValueReader {
 public:
  // A value at the cursor; expected: the type it must fit, or any when empty (an aggregate then tells).
  KrlValue read(KrlTokenCursor& c, std::optional<KrlValue::Type> expected, const char* what) const;

  void declare(KrlTokenCursor& c);  // DECL type name [= value]
  void assign(KrlTokenCursor& c);   // name = value, or name.component = number

  bool has_variable(const std::string& name) const { return variables_.count(name) != 0; }

 private:
  KrlValue aggregate(KrlTokenCursor& c, const KrlToken& open, std::optional<KrlValue::Type> expected) const;

  std::map<std::string, KrlValue> variables_;
};

}  // namespace nurbsd::interp::krl
