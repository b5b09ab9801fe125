#include "tools/machine-file/HomingPlan.hpp"

#include <fmt/format.h>

#include "tools/machine-file/MachineTableReader.hpp"

namespace nurbsd::machine {

namespace {

// Methods whose home is where the drive stands: no search, no speeds.
bool current_position(int method) { return method == 35 || method == 37; }

std::size_t joint_named(const MachineTableReader& r, const std::string& key, const std::string& name,
                        const kinematics::Kinematics& k) {
  const auto joints = k.joints();
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == name) return j;
  r.fail(key, fmt::format("no joint '{}' in [[joints]]", name));
}

JointHoming read_joint(const std::filesystem::path& file, const toml::table& homing, std::size_t j,
                       const kinematics::Kinematics& k) {
  const kinematics::JointLimit& limit = k.joints()[j];
  const std::string name = limit.name;
  const toml::table* t = homing[name].as_table();
  const MachineTableReader outer(file, homing, "[homing]");
  if (!t) outer.fail(name, fmt::format("missing; expected a table [homing.{}] for the joint in `order`", name));
  const MachineTableReader r(file, *t, "[homing." + name + "]");
  JointHoming h;
  h.joint = j;
  const char* unit = kinematics::user_unit(limit);
  if (const auto text = (*t)["method"].value<std::string>()) {
    if (*text != "absolute") r.fail("method", "expected a CiA 402 homing method (integer) or \"absolute\"");
  } else {
    const auto m = (*t)["method"].value<std::int64_t>();
    if (!m || *m == 0 || *m < -128 || *m > 127)
      r.fail("method", "expected a CiA 402 homing method (0x6098: -128..127, not 0) or \"absolute\"");
    h.method = int(*m);
  }
  if (!h.method) return h;  // an absolute encoder's position is the machine's already
  h.position = r.number("position", fmt::format("the joint position the home point gets ({})", unit));
  const double lo = kinematics::to_user_units(limit, limit.min), hi = kinematics::to_user_units(limit, limit.max);
  if (h.position < lo - 1e-9 || h.position > hi + 1e-9)
    r.fail("position", fmt::format("expected a position inside the travel {:.6g}..{:.6g} {}", lo, hi, unit));
  if (h.method && !current_position(*h.method)) {
    h.search_speed = r.positive("search_speed", fmt::format("the speed towards the switch ({}/s)", unit));
    h.zero_speed = r.positive("zero_speed", fmt::format("the speed off the switch ({}/s)", unit));
    h.acceleration = r.positive("acceleration", fmt::format("the search's acceleration ({}/s^2)", unit));
  }
  return h;
}

}  // namespace

std::optional<HomingPlan> read_homing_plan(const std::filesystem::path& file, const toml::table& root,
                                           const kinematics::MachineKinematics& kinematics) {
  const toml::table* homing = root["homing"].as_table();
  if (!homing) {
    if (root.contains("homing")) MachineTableReader(file, root, "").fail("homing", "expected a table");
    return std::nullopt;
  }
  const kinematics::Kinematics& k = *kinematics.kinematics;
  const MachineTableReader r(file, *homing, "[homing]");
  HomingPlan plan;
  if (r.has("required")) {
    const auto required = (*homing)["required"].value<bool>();
    if (!required) r.fail("required", "expected true or false");
    plan.required = *required;
  }
  const toml::array* order = (*homing)["order"].as_array();
  if (!order || order->empty())
    r.fail("order", "expected the steps of homing, e.g. [[\"Z\"], [\"X\"], [\"Y1\", \"Y2\"]] (joints of a step home together)");
  std::vector<int> seen(std::size_t(k.joint_count()), 0);
  for (const toml::node& step_node : *order) {
    const toml::array* step = step_node.as_array();
    if (!step || step->empty()) r.fail("order", "expected each step as a non-empty array of joint names");
    std::vector<std::size_t> joints;
    for (const toml::node& name_node : *step) {
      const auto name = name_node.value<std::string>();
      if (!name) r.fail("order", "expected joint names (strings)");
      const std::size_t j = joint_named(r, "order", *name, k);
      if (seen[j]++) r.fail("order", fmt::format("joint '{}' is named twice", *name));
      joints.push_back(j);
    }
    plan.steps.push_back(std::move(joints));
  }
  for (std::size_t j = 0; j < seen.size(); ++j) {
    if (!seen[j]) r.fail("order", fmt::format("joint '{}' is in no step: every joint homes", k.joints()[j].name));
    plan.joints.push_back(read_joint(file, *homing, j, k));
  }
  return plan;
}

}  // namespace nurbsd::machine
