#include "tools/nurbsd/MachineName.hpp"

#include <stdexcept>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "hal/dds/SampleCheck.hpp"

namespace nurbsd::daemon {

std::string machine_name_problem(const std::string& name) {
  if (name.empty() || name.size() > hal::SampleLimits::machine_chars) {
    return fmt::format("1 to {} characters", hal::SampleLimits::machine_chars);
  }
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                    c == '_' || c == '.';
    if (!ok) return "only letters, digits, '-', '_' and '.'";
  }
  return {};
}

std::string read_machine_name(const std::filesystem::path& machine_file) {
  toml::table machine;
  try {
    machine = toml::parse_file(machine_file.string());
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    throw std::runtime_error(
        fmt::format("{}:{}:{}: {}", machine_file.string(), at.line, at.column, e.description()));
  }
  const std::optional<std::string> name = machine["name"].value<std::string>();
  if (!name) {
    throw std::runtime_error(fmt::format("{}: key 'name': expected a string (the machine name)", machine_file.string()));
  }
  if (const std::string problem = machine_name_problem(*name); !problem.empty()) {
    throw std::runtime_error(fmt::format("{}: key 'name': '{}' is not a machine name: expected {}",
                                         machine_file.string(), *name, problem));
  }
  return *name;
}

}  // namespace nurbsd::daemon
