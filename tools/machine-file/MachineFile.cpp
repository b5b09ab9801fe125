#include "tools/machine-file/MachineFile.hpp"

#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "kinematics/GantryXyz.hpp"
#include "tools/machine-file/KinematicsReader.hpp"
#include "tools/machine-file/MachineTableReader.hpp"

namespace nurbsd::machine {

namespace {

const toml::table& section(const std::filesystem::path& file, const toml::table& root, const std::string& key,
                           const std::string& expected) {
  const toml::table* t = root[key].as_table();
  if (!t) MachineTableReader(file, root, "").fail(key, "missing; expected a [" + key + "] table with " + expected);
  return *t;
}

void read_path(const std::filesystem::path& file, const toml::table& root, MachineFile& m) {
  const toml::table& cycle = section(file, root, "cycle", "hz");
  m.cycle_hz = MachineTableReader(file, cycle, "[cycle]").positive("hz", "the interpolation rate (Hz)");
  m.limits.cycle_s = 1.0 / m.cycle_hz;
  const toml::table& path = section(file, root, "path", "tolerance_mm, max_feed_mm_s, max_accel_mm_s2, max_jerk_mm_s3");
  const MachineTableReader r(file, path, "[path]");
  m.limits.tolerance_mm = r.positive("tolerance_mm", "the chord tolerance (mm)");
  m.limits.max_feed_mm_s = r.positive("max_feed_mm_s", "the path speed limit (mm/s)");
  m.limits.max_accel_mm_s2 = r.positive("max_accel_mm_s2", "the path acceleration limit (mm/s^2)");
  m.limits.max_jerk_mm_s3 = r.positive("max_jerk_mm_s3", "the path jerk limit (mm/s^3)");
  m.interpreter.start_mm = r.vector3_or("start_mm", Eigen::Vector3d::Zero());
  if (r.has("max_orientation_deg_s"))
    m.limits.max_orientation_rad_s = r.positive("max_orientation_deg_s", "the tool orientation speed limit (deg/s)") * M_PI / 180.0;
  // A turn on the spot (a move that only turns the tool) is planned within it; without it one is refused.
  if (r.has("max_orientation_accel_deg_s2"))
    m.limits.max_orientation_accel_rad_s2 =
        r.positive("max_orientation_accel_deg_s2", "the tool orientation acceleration limit (deg/s^2)") * M_PI / 180.0;
  // Runs of short lines become one curve within this (or a smaller G64 P); default the chord tolerance.
  const std::string fit = "the tolerance for fitting runs of short lines (mm; 0: no fitting)";
  m.fit.tolerance_mm = r.number_or("fit_tolerance_mm", m.limits.tolerance_mm, fit);
  if (m.fit.tolerance_mm < 0.0) r.fail("fit_tolerance_mm", "expected " + fit + " of at least 0");
  // G64 without P: no blend (the junction speed) unless the machine gives a tolerance.
  m.interpreter.blend_tolerance_mm =
      r.number_or("blend_tolerance_mm", 0.0, "the G64 blend tolerance without P (mm, >= 0)");
  if (m.interpreter.blend_tolerance_mm < 0.0)
    r.fail("blend_tolerance_mm", "expected the G64 blend tolerance without P (mm) >= 0");
}

void read_work_offsets(const std::filesystem::path& file, const toml::table& root, MachineFile& m) {
  const toml::table* offsets = root["work_offsets"].as_table();
  if (!offsets) return;  // G54 at the machine origin; others refused by the interpreter
  const MachineTableReader r(file, *offsets, "[work_offsets]");
  for (const auto& [key, value] : *offsets) {
    const std::string name(key.str());
    int code = 0;
    if (name.size() != 3 || (name[0] != 'G' && name[0] != 'g') ||
        std::from_chars(name.data() + 1, name.data() + 3, code).ec != std::errc{} || code < 54 || code > 59)
      r.fail(name, "expected a work offset named G54 to G59");
    m.interpreter.work_offsets[code] = r.vector3_or(name, Eigen::Vector3d::Zero());
  }
}

// [[tools]]: one table per tool, { number, length_mm, diameter_mm } (machines/README.md).
void read_tools(const std::filesystem::path& file, const toml::table& root, MachineFile& m) {
  const toml::node* node = root.get("tools");
  if (!node) return;
  const toml::array* tools = node->as_array();
  if (!tools || !tools->is_array_of_tables())
    MachineTableReader(file, root, "").fail("tools", "expected [[tools]] tables: number, length_mm, diameter_mm");
  for (std::size_t i = 0; i < tools->size(); ++i) {
    const toml::table& entry = *(*tools)[i].as_table();
    const MachineTableReader r(file, entry, "[[tools]] #" + std::to_string(i + 1));
    const double number = r.number("number", "the tool number (1, 2, ...)");
    if (!(number >= 1 && number <= 99999) || number != std::floor(number))
      r.fail("number", "expected a whole tool number from 1 to 99999");
    const int n = static_cast<int>(number);
    if (m.interpreter.tools.tools().count(n)) r.fail("number", "tool " + std::to_string(n) + " is listed twice");
    interp::Tool tool;
    tool.offset_mm.z() = r.number("length_mm", "the tool length offset (mm; G43 H)");
    tool.diameter_mm = r.number_or("diameter_mm", 0.0, "the tool diameter (mm)");
    if (tool.diameter_mm < 0.0) r.fail("diameter_mm", "expected the tool diameter (mm) of at least 0");
    m.interpreter.tools.set(n, tool);
  }
}

// [homes]: G28's and G30's positions (machine coordinates) until a program stores others.
void read_homes(const std::filesystem::path& file, const toml::table& root, MachineFile& m) {
  const toml::table* homes = root["homes"].as_table();
  if (!homes) return;
  const MachineTableReader r(file, *homes, "[homes]");
  m.interpreter.g28_home_mm = r.vector3_or("g28_mm", Eigen::Vector3d::Zero());
  m.interpreter.g30_home_mm = r.vector3_or("g30_mm", Eigen::Vector3d::Zero());
}

// [interpreter].subroutine_path: directories relative to the machine file, each of which must exist
// (LinuxCNC drops a missing one without a word: here a typo is an error at load).
interp::SubroutinePath read_subroutine_path(const std::filesystem::path& file, const MachineTableReader& r) {
  const std::string expected = "an array of directories (relative to the machine file) for subroutine files";
  std::vector<std::filesystem::path> dirs;
  for (const std::filesystem::path dir : r.strings("subroutine_path", expected)) {
    std::filesystem::path resolved = std::filesystem::absolute(dir.is_absolute() ? dir : file.parent_path() / dir);
    std::error_code error;
    if (!std::filesystem::is_directory(resolved, error))
      r.fail("subroutine_path", fmt::format("'{}' is not a directory; expected {}", resolved.lexically_normal().string(), expected));
    dirs.push_back(resolved.lexically_normal());
  }
  return interp::SubroutinePath(std::move(dirs));
}

// [interpreter].parameter_file and tool_table_file: relative to the machine file; without them
// nothing is kept. The tool table starts from [[tools]] (read before) while its file does not exist.
void read_interpreter(const std::filesystem::path& file, const toml::table& root, MachineFile& m) {
  const toml::table* interpreter = root["interpreter"].as_table();
  if (!interpreter) return;
  const MachineTableReader r(file, *interpreter, "[interpreter]");
  if (r.has("subroutine_path")) m.interpreter.subroutine_path = read_subroutine_path(file, r);
  const auto beside = [&](const char* key, const char* what) {
    const std::filesystem::path kept = r.string(key, what);
    return kept.is_absolute() ? kept : file.parent_path() / kept;
  };
  if (r.has("parameter_file"))
    m.kept_parameters = std::make_shared<KeptParameters>(
        beside("parameter_file", "the parameter file's name (relative to the machine file)"));
  if (r.has("tool_table_file"))
    m.kept_tools = std::make_shared<KeptToolTable>(
        beside("tool_table_file", "the tool table file's name (relative to the machine file)"), m.interpreter.tools);
}

// A gantry's axis limits are its motors' (the slower of two on one axis; jerk infinite unless
// given); a robot's Cartesian axes are no motors, so only the path limits bound them.
void read_axis_limits(MachineFile& m) {
  const auto* gantry = dynamic_cast<const kinematics::GantryXyz*>(m.kinematics.kinematics.get());
  if (!gantry) return;
  const auto joints = gantry->joints();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    planner::AxisLimit& axis = m.limits.axes[static_cast<std::size_t>(gantry->motors()[i].axis)];
    axis.max_velocity = std::min(axis.max_velocity, joints[i].max_velocity);
    axis.max_accel = std::min(axis.max_accel, joints[i].max_accel);
    axis.max_jerk = std::min(axis.max_jerk, joints[i].max_jerk);
  }
}

// "fixed_orient" (tool_orientation_rpy_deg throughout) or "x_tangent_pose" (tool X along the path);
// the other modes need a target orientation per move, which G-code does not give.
void read_orientation_mode(const std::filesystem::path& file, const toml::table& root, MachineFile& m) {
  const toml::table* kin = root["kinematics"].as_table();
  if (!kin || !kin->contains("orientation_mode")) return;
  const MachineTableReader r(file, *kin, "[kinematics]");
  const std::string expected = "\"fixed_orient\" or \"x_tangent_pose\"";
  const std::string mode = r.string("orientation_mode", expected);
  if (m.kind != "serial_6r") r.fail("orientation_mode", "only a robot (kind = \"serial_6r\") has a tool orientation");
  if (mode == "fixed_orient") m.orientation_mode = planner::OrientationMode::fixed_orient;
  else if (mode == "x_tangent_pose") m.orientation_mode = planner::OrientationMode::x_tangent_pose;
  else r.fail("orientation_mode", "expected " + expected + ", got \"" + mode + "\"");
}

// The one place a machine file is parsed; `source` names it in errors.
toml::table parse(std::string_view text, const std::filesystem::path& source) {
  try {
    return toml::parse(text, source.string());
  } catch (const toml::parse_error& e) {
    throw MachineFileError(source.string() + ":" + std::to_string(e.source().begin.line) + ":" +
                           std::to_string(e.source().begin.column) + ": " + std::string(e.description()));
  }
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw MachineFileError(file.string() + ": cannot open the machine file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

kinematics::MachineKinematics read_name_kind_kinematics(const std::filesystem::path& file, const toml::table& root,
                                                        std::string& name, std::string& kind) {
  const MachineTableReader top(file, root, "");
  name = top.string("name", "the machine name (a string)");
  kind = top.string("kind", "\"gantry_xyz\" or \"serial_6r\"");
  kinematics::MachineKinematics k = read_kinematics(file, root, kind);
  k.name = name;
  return k;
}

// [bus] and [[drives]] are hal's sections: its reader checks them, as MachineFileErrors here.
void read_bus(const std::filesystem::path& file, const toml::table& root, MachineFile& m) {
  if (!root.contains("bus") && !root.contains("drives")) return;
  try {
    m.bus = hal::read_bus_config(root, file.string());
  } catch (const std::runtime_error& e) {
    throw MachineFileError(e.what());
  }
}

// [spindle], [io] and [program]: what the machine codes drive, and what the interpreter checks them against.
void read_machine_io(const std::filesystem::path& file, const toml::table& root, MachineFile& m) {
  interp::MachineCodeSettings codes;
  if (const toml::table* s = root["spindle"].as_table()) {
    const MachineTableReader r(file, *s, "[spindle]");
    SpindleSettings spindle;
    spindle.node = static_cast<int>(r.positive("node", "the spindle drive's node-ID (1 to 127)"));
    spindle.counts_per_rpm = r.has("counts_per_rpm") ? r.positive("counts_per_rpm", "drive velocity units per rpm") : 1.0;
    spindle.max_rpm = r.positive("max_rpm", "the spindle's top speed (rpm)");
    spindle.min_rpm = r.number_or("min_rpm", 0.0, "the spindle's lowest speed (rpm, >= 0)");
    if (spindle.min_rpm < 0.0 || spindle.min_rpm > spindle.max_rpm)
      r.fail("min_rpm", "expected the spindle's lowest speed (rpm) from 0 to max_rpm");
    spindle.accel_rpm_s = r.positive("accel_rpm_s", "the spindle's acceleration (rpm/s)");
    spindle.at_speed_percent = r.number_or("at_speed_percent", 2.0, "the at-speed tolerance (% of the speed)");
    if (!(spindle.at_speed_percent > 0.0 && spindle.at_speed_percent <= 50.0))
      r.fail("at_speed_percent", "expected the at-speed tolerance, more than 0 and at most 50 (% of the speed)");
    const auto required = (*s)["required_for_feed"];
    if (required && !required.is_boolean()) r.fail("required_for_feed", "expected true or false");
    spindle.required_for_feed = required.value_or(false);
    codes.spindle = interp::SpindleRange{spindle.min_rpm, spindle.max_rpm, spindle.required_for_feed};
    m.spindle = spindle;
  }
  if (const toml::table* io = root["io"].as_table()) {
    const MachineTableReader r(file, *io, "[io]");
    m.io.node = static_cast<int>(r.positive("node", "the digital I/O node's node-ID (1 to 127)"));
    const std::string bit = "an output bit of 0x6200:01, 0 to 7";
    const auto read_bit = [&](const std::string& key) {
      const double b = r.number(key, bit);
      if (b < 0 || b > 7 || b != static_cast<int>(b)) r.fail(key, "expected " + bit);
      return static_cast<int>(b);
    };
    if (r.has("mist")) m.io.mist = read_bit("mist");
    if (r.has("flood")) m.io.flood = read_bit("flood");
    if (const toml::array* outputs = (*io)["outputs"].as_array()) {
      for (const toml::node& n : *outputs) {
        const auto b = n.value<std::int64_t>();
        if (!b || *b < 0 || *b > 7) r.fail("outputs", "expected an array of output bits (0 to 7), M62-M65 P0, P1, ...");
        m.io.outputs.push_back(static_cast<int>(*b));
      }
    } else if (r.has("outputs")) {
      r.fail("outputs", "expected an array of output bits (0 to 7), M62-M65 P0, P1, ...");
    }
    codes.mist = m.io.mist.has_value();
    codes.flood = m.io.flood.has_value();
    codes.digital_outputs = static_cast<int>(m.io.outputs.size());
  }
  if (const toml::table* program = root["program"].as_table()) {
    const auto optional_stop = (*program)["optional_stop"];
    if (optional_stop && !optional_stop.is_boolean())
      MachineTableReader(file, *program, "[program]").fail("optional_stop", "expected true or false");
    m.optional_stop = optional_stop.value_or(true);
  }
  m.interpreter.machine_codes = codes;
}

// [[joints]] soft_min / soft_max, inside each joint's hard travel; the travel where not given.
SoftLimits read_soft_limits(const std::filesystem::path& file, const toml::table& root,
                            const kinematics::MachineKinematics& kinematics) {
  std::vector<SoftLimit> joints;
  const auto limits = kinematics.kinematics->joints();
  const toml::array* tables = root["joints"].as_array();
  for (std::size_t j = 0; j < limits.size(); ++j) {
    const kinematics::JointLimit& hard = limits[j];
    SoftLimit limit{hard.min, hard.max, false};
    const toml::table* t = tables && j < tables->size() ? (*tables)[j].as_table() : nullptr;
    if (t) {
      const MachineTableReader r(file, *t, "[[joints]][" + std::to_string(j) + "]");
      const char* unit = kinematics::user_unit(hard);
      auto bound = [&](const char* key, double& value) {
        if (!r.has(key)) return;
        const double v = kinematics::from_user_units(hard, r.number(key, fmt::format("a number ({})", unit)));
        if (v < hard.min - 1e-12 || v > hard.max + 1e-12)
          r.fail(key, fmt::format("expected a soft limit inside the travel {:.6g}..{:.6g} {}",
                                  kinematics::to_user_units(hard, hard.min), kinematics::to_user_units(hard, hard.max), unit));
        value = v;
        limit.from_file = true;
      };
      bound("soft_min", limit.min);
      bound("soft_max", limit.max);
      if (!(limit.min < limit.max)) r.fail(r.has("soft_max") ? "soft_max" : "soft_min", "expected soft_min below soft_max");
    }
    joints.push_back(limit);
  }
  return SoftLimits(std::move(joints));
}

}  // namespace

MachineFile load_machine_file(const std::filesystem::path& file) {
  const toml::table root = parse(read_text(file), file);
  MachineFile m;
  m.path = file;
  m.kinematics = read_name_kind_kinematics(file, root, m.name, m.kind);
  read_path(file, root, m);
  read_work_offsets(file, root, m);
  read_tools(file, root, m);
  read_homes(file, root, m);
  read_interpreter(file, root, m);
  read_machine_io(file, root, m);
  read_axis_limits(m);
  read_orientation_mode(file, root, m);
  m.soft_limits = read_soft_limits(file, root, m.kinematics);
  if (const std::string err = planner::check_limits(m.limits); !err.empty())
    throw MachineFileError(file.string() + ": [path]: " + err);
  read_bus(file, root, m);
  m.homing = read_homing_plan(file, root, m.kinematics);
  return m;
}

kinematics::MachineKinematics parse_machine_kinematics(std::string_view text, const std::filesystem::path& source) {
  std::string name, kind;
  return read_name_kind_kinematics(source, parse(text, source), name, kind);
}

kinematics::MachineKinematics load_machine_kinematics(const std::filesystem::path& file) {
  return parse_machine_kinematics(read_text(file), file);
}

}  // namespace nurbsd::machine
