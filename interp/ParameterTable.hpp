#pragma once
// RS274/NGC parameters: numbered #1..#5602 (unset reads 0, as the standard says), and LinuxCNC's
// named parameters: #<_name> is global, any other #<name> is local to the subroutine call (or the
// main program) that set it. A call gets its own #1..#30 (its arguments) and its own named locals;
// returning restores the caller's. Reading a named parameter nobody set is an error for the caller.

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace nurbsd::interp {

class ParameterTable {
 public:
  static constexpr int first = 1;
  static constexpr int last = 5602;
  static constexpr int call_arguments = 30;  // #1..#30 are a call's own

  ParameterTable() : frames_(1) {}

  static bool valid(int index) { return index >= first && index <= last; }
  double get(int index) const { return values_[static_cast<std::size_t>(index)]; }
  void set(int index, double value) { values_[static_cast<std::size_t>(index)] = value; }

  // `name` upper case without spaces, without the brackets. LinuxCNC's names for numbered
  // parameters (#<_x> is #5420, #<_abs_x> #5021, ...) read those.
  std::optional<double> named(std::string_view name) const;
  void set_named(std::string_view name, double value);

  // A subroutine call: #1..#30 become the arguments (the rest 0), with fresh named locals.
  void push_call(std::span<const double> arguments);
  void pop_call();
  std::size_t call_depth() const { return frames_.size() - 1; }

 private:
  struct Frame {
    std::array<double, call_arguments> caller_arguments{};
    std::map<std::string, double, std::less<>> locals;
  };
  static bool global(std::string_view name) { return !name.empty() && name.front() == '_'; }

  std::array<double, last + 1> values_{};
  std::vector<Frame> frames_;
  std::map<std::string, double, std::less<>> globals_;
};

}  // namespace nurbsd::interp
