#include "hal/BusConfig.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nurbsd::hal {

namespace {

class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const toml::node* at, std::string_view key, std::string_view expected) const {
    std::string where(source_);
    if (at && at->source().begin) where += fmt::format(":{}:{}", at->source().begin.line, at->source().begin.column);
    throw std::runtime_error(fmt::format("{}: {}: expected {}", where, key, expected));
  }

  const toml::table& table(const toml::table& parent, std::string_view key) const {
    const toml::node* n = parent.get(key);
    if (!n || !n->is_table()) fail(n ? n : &parent, fmt::format("[{}]", key), "a table");
    return *n->as_table();
  }

  // An integer (or a number with an integral value) in [lo, hi].
  std::int64_t integer(const toml::table& t, std::string_view key, std::string_view name, std::int64_t lo,
                       std::int64_t hi) const {
    const toml::node* n = t.get(key);
    const auto expected = fmt::format("an integer in [{}, {}]", lo, hi);
    if (!n) fail(&t, name, expected + " (missing)");
    if (auto v = n->value<std::int64_t>(); v && n->is_integer() && *v >= lo && *v <= hi) return *v;
    fail(n, name, expected);
  }

  std::int64_t integer_or(const toml::table& t, std::string_view key, std::string_view name, std::int64_t lo,
                          std::int64_t hi, std::int64_t fallback) const {
    return t.contains(key) ? integer(t, key, name, lo, hi) : fallback;
  }

  double number(const toml::table& t, std::string_view key, std::string_view name, double lo, double hi) const {
    const toml::node* n = t.get(key);
    const auto expected = fmt::format("a number in ({}, {}]", lo, hi);
    if (!n) fail(&t, name, expected + " (missing)");
    if (auto v = n->value<double>(); v && (n->is_integer() || n->is_floating_point()) && *v > lo && *v <= hi)
      return *v;
    fail(n, name, expected);
  }

  bool boolean_or(const toml::table& t, std::string_view key, std::string_view name, bool fallback) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(n, name, "true or false");
    return *n->value<bool>();
  }

  std::string text(const toml::table& t, std::string_view key, std::string_view name) const {
    const toml::node* n = t.get(key);
    if (!n || !n->is_string()) fail(n ? n : &t, name, "a string");
    return *n->value<std::string>();
  }

 private:
  std::string_view source_;
};

}  // namespace

const char* to_string(AbortConnection reaction) {
  switch (reaction) {
    case AbortConnection::none: return "none";
    case AbortConnection::fault: return "fault";
    case AbortConnection::disable_voltage: return "disable_voltage";
    case AbortConnection::quick_stop: return "quick_stop";
  }
  return "?";
}

std::vector<std::uint8_t> BusConfig::nodes() const {
  std::vector<std::uint8_t> out;
  for (const auto& d : drives) out.push_back(d.node);
  if (spindle) out.push_back(spindle->node);
  if (io) out.push_back(io->node);
  return out;
}

BusConfig read_bus_config(const toml::table& machine, std::string_view source_name) {
  const Reader r(source_name);
  BusConfig c;
  const auto& cycle = r.table(machine, "cycle");
  c.cycle_hz = r.number(cycle, "hz", "[cycle].hz", 0, 20000);
  c.planner_lead_ms = double(r.integer_or(cycle, "planner_lead_ms", "[cycle].planner_lead_ms", 5, 10000, 40));

  const auto& bus = r.table(machine, "bus");
  c.bitrate = std::uint32_t(r.integer(bus, "bitrate", "[bus].bitrate", 10'000, 1'000'000));
  c.heartbeat_ms = std::uint16_t(r.integer(bus, "heartbeat_ms", "[bus].heartbeat_ms", 1, 65535));
  c.following_error_window =
      std::uint32_t(r.integer(bus, "following_error_window", "[bus].following_error_window", 1, 0x7FFFFFFF));
  c.master_node = std::uint8_t(r.integer_or(bus, "master_node", "[bus].master_node", 1, 127, c.master_node));
  c.master_heartbeat_ms = std::uint16_t(
      r.integer_or(bus, "master_heartbeat_ms", "[bus].master_heartbeat_ms", 1, 65535, c.master_heartbeat_ms));
  // The consumer must allow at least one late heartbeat: more than one producer period.
  c.master_heartbeat_timeout_ms =
      std::uint16_t(r.integer_or(bus, "master_heartbeat_timeout_ms", "[bus].master_heartbeat_timeout_ms",
                                 c.master_heartbeat_ms + 1, 65535, 3 * std::int64_t(c.master_heartbeat_ms)));
  if (const toml::node* n = bus.get("abort_connection")) {
    const std::string v = r.text(bus, "abort_connection", "[bus].abort_connection");
    bool known = false;
    for (auto a : {AbortConnection::none, AbortConnection::fault, AbortConnection::disable_voltage,
                   AbortConnection::quick_stop}) {
      if (v == to_string(a)) c.abort_connection = a, known = true;
    }
    if (!known) r.fail(n, "[bus].abort_connection", "\"quick_stop\", \"disable_voltage\", \"fault\" or \"none\"");
  }
  c.quick_stop_option =
      std::int16_t(r.integer_or(bus, "quick_stop_option", "[bus].quick_stop_option", -32768, 32767, c.quick_stop_option));
  c.fault_reaction =
      std::int16_t(r.integer_or(bus, "fault_reaction", "[bus].fault_reaction", -32768, 32767, c.fault_reaction));
  // A drive answers every SYNC at once; the default leaves a host under load 20 ms, at least 2 cycles.
  const auto tpdo_timeout_ms = r.integer_or(bus, "tpdo_timeout_ms", "[bus].tpdo_timeout_ms", 1, 60000, 20);
  c.tpdo_timeout_cycles =
      std::uint16_t(std::clamp<double>(std::ceil(double(tpdo_timeout_ms) * c.cycle_hz / 1000.0), 2.0, 65535.0));
  c.enable_at_start = r.boolean_or(bus, "enable_at_start", "[bus].enable_at_start", false);

  const toml::array* joints = machine.get_as<toml::array>("joints");
  if (!joints || joints->empty()) r.fail(&machine, "[[joints]]", "at least one joint (drives name their joint)");
  for (std::size_t i = 0; i < joints->size(); ++i) {
    const toml::table* j = (*joints)[i].as_table();
    if (!j) r.fail(&(*joints)[i], fmt::format("[[joints]][{}]", i), "a table");
    c.joints.push_back(r.text(*j, "name", fmt::format("[[joints]][{}].name", i)));
  }

  const toml::array* drives = machine.get_as<toml::array>("drives");
  if (!drives || drives->empty()) r.fail(&machine, "[[drives]]", "at least one drive");
  for (std::size_t i = 0; i < drives->size(); ++i) {
    const toml::table* d = (*drives)[i].as_table();
    const auto key = [i](std::string_view k) { return fmt::format("[[drives]][{}].{}", i, k); };
    if (!d) r.fail(&(*drives)[i], fmt::format("[[drives]][{}]", i), "a table");
    DriveMapping m;
    m.node = std::uint8_t(r.integer(*d, "node", key("node"), 1, 127));
    if (m.node == c.master_node)
      r.fail(d->get("node"), key("node"), fmt::format("a node id other than [bus].master_node ({})", c.master_node));
    if (std::any_of(c.drives.begin(), c.drives.end(), [&](const DriveMapping& o) { return o.node == m.node; }))
      r.fail(d->get("node"), key("node"), fmt::format("a node id not used by another drive ({} is)", m.node));
    m.joint = r.text(*d, "joint", key("joint"));
    const auto it = std::find(c.joints.begin(), c.joints.end(), m.joint);
    if (it == c.joints.end())
      r.fail(d->get("joint"), key("joint"), fmt::format("the name of one of the [[joints]], not '{}'", m.joint));
    m.joint_index = std::size_t(it - c.joints.begin());
    m.counts_per_unit = r.number(*d, "counts_per_unit", key("counts_per_unit"), 0, 1e9);
    m.sign = int(r.integer_or(*d, "sign", key("sign"), -1, 1, 1));
    if (m.sign == 0) r.fail(d->get("sign"), key("sign"), "1 or -1");
    m.offset_counts =
        std::int32_t(r.integer_or(*d, "offset_counts", key("offset_counts"), -0x7FFFFFFF, 0x7FFFFFFF, 0));
    c.drives.push_back(std::move(m));
  }
  const auto node_taken = [&c](std::uint8_t node) {
    return std::any_of(c.drives.begin(), c.drives.end(), [&](const DriveMapping& o) { return o.node == node; }) ||
           (c.spindle && c.spindle->node == node);
  };
  if (const toml::table* s = machine.get_as<toml::table>("spindle")) {
    SpindleMapping m;
    m.node = std::uint8_t(r.integer(*s, "node", "[spindle].node", 1, 127));
    if (node_taken(m.node)) r.fail(s->get("node"), "[spindle].node", fmt::format("a node id no drive uses ({} is)", m.node));
    m.counts_per_rpm = s->contains("counts_per_rpm") ? r.number(*s, "counts_per_rpm", "[spindle].counts_per_rpm", 0, 1e6) : 1.0;
    m.max_rpm = r.number(*s, "max_rpm", "[spindle].max_rpm", 0, 1e6);
    m.accel_rpm_s = r.number(*s, "accel_rpm_s", "[spindle].accel_rpm_s", 0, 1e7);
    c.spindle = m;
  }
  if (const toml::table* io = machine.get_as<toml::table>("io")) {
    IoNodeMapping m;
    m.node = std::uint8_t(r.integer(*io, "node", "[io].node", 1, 127));
    if (node_taken(m.node))
      r.fail(io->get("node"), "[io].node", fmt::format("a node id no drive or spindle uses ({} is)", m.node));
    c.io = m;
  }
  for (std::size_t j = 0; j < c.joints.size(); ++j) {
    if (std::none_of(c.drives.begin(), c.drives.end(), [j](const DriveMapping& m) { return m.joint_index == j; }))
      r.fail(drives, "[[drives]]", fmt::format("a drive for joint '{}'", c.joints[j]));
  }
  return c;
}

}  // namespace nurbsd::hal
