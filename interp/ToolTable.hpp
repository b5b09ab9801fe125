#pragma once
// The machine's tool table: what G43 H, G41/G42 D and M6 know of a tool. It comes from the
// machine file's [[tools]] or its tool table file (ToolTableFile.hpp), and a program changes the
// interpreter's copy with G10 L1/L10/L11, which the daemon keeps in that file for the next job.
// Tool 0 is "no tool": it is always there, with length and diameter 0.

#include <Eigen/Core>
#include <initializer_list>
#include <map>
#include <optional>
#include <utility>

namespace nurbsd::interp {

struct Tool {
  // The tool length offset that G43 applies: z is the tool's length; x and y are 0 on a milling
  // machine unless the table or G10 L1 says otherwise.
  Eigen::Vector3d offset_mm = Eigen::Vector3d::Zero();
  double diameter_mm = 0.0;  // for cutter compensation (D)

  double length_mm() const { return offset_mm.z(); }
};

class ToolTable {
 public:
  ToolTable() = default;
  ToolTable(std::initializer_list<std::pair<const int, Tool>> tools) : tools_(tools) {}

  std::optional<Tool> find(int number) const {
    if (number == 0) return Tool{};
    auto found = tools_.find(number);
    if (found == tools_.end()) return std::nullopt;
    return found->second;
  }
  void set(int number, const Tool& tool) { tools_[number] = tool; }
  const std::map<int, Tool>& tools() const { return tools_; }

 private:
  std::map<int, Tool> tools_;
};

}  // namespace nurbsd::interp
