#include "interp/ParameterTable.hpp"

#include <algorithm>

namespace nurbsd::interp {

namespace {

struct Alias {
  std::string_view name;
  int index;
};
constexpr Alias aliases[] = {
    {"_X", 5420},     {"_Y", 5421},     {"_Z", 5422},     {"_ABS_X", 5021}, {"_ABS_Y", 5022},
    {"_ABS_Z", 5023}, {"_CURRENT_TOOL", 5400},
};

}  // namespace

std::optional<double> ParameterTable::named(std::string_view name) const {
  if (global(name))
    for (const Alias& a : aliases)
      if (a.name == name) return get(a.index);
  const auto& scope = global(name) ? globals_ : frames_.back().locals;
  auto found = scope.find(name);
  if (found == scope.end()) return std::nullopt;
  return found->second;
}

void ParameterTable::set_named(std::string_view name, double value) {
  auto& scope = global(name) ? globals_ : frames_.back().locals;
  auto found = scope.find(name);
  if (found != scope.end())
    found->second = value;
  else
    scope.emplace(std::string(name), value);
}

void ParameterTable::push_call(std::span<const double> arguments) {
  Frame frame;
  std::copy_n(values_.begin() + first, call_arguments, frame.caller_arguments.begin());
  frames_.push_back(std::move(frame));
  for (int i = 0; i < call_arguments; ++i)
    values_[static_cast<std::size_t>(first + i)] =
        static_cast<std::size_t>(i) < arguments.size() ? arguments[static_cast<std::size_t>(i)] : 0.0;
}

void ParameterTable::pop_call() {
  if (frames_.size() < 2) return;
  std::copy_n(frames_.back().caller_arguments.begin(), call_arguments, values_.begin() + first);
  frames_.pop_back();
}

}  // namespace nurbsd::interp
