#pragma once
// Typed reads of one table of a machine file (toml++), every complaint naming the file, the
// line:column, the table and the key, and what was expected.
#include <toml++/toml.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tools/machine-file/MachineFileError.hpp"

namespace nurbsd::machine {

class MachineTableReader {
 public:
  MachineTableReader(const std::filesystem::path& file, const toml::table& table, std::string where)
      : file_(file), table_(table), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const {
    const toml::node* node = table_.get(key);
    const toml::source_region& at = node ? node->source() : table_.source();
    std::ostringstream msg;
    msg << file_.string();
    if (at.begin.line > 0) msg << ':' << at.begin.line << ':' << at.begin.column;
    msg << ": " << where_ << (where_.empty() ? "" : ".") << key << ": " << expected;
    throw MachineFileError(msg.str());
  }

  bool has(const std::string& key) const { return table_.contains(key); }

  std::string string(const std::string& key, const std::string& expected) const {
    const auto v = table_[key].value<std::string>();
    if (!v || v->empty()) fail(key, has(key) ? "expected " + expected : "missing; expected " + expected);
    return *v;
  }

  double number(const std::string& key, const std::string& expected) const {
    const auto v = table_[key].value<double>();
    if (!v || !std::isfinite(*v)) fail(key, has(key) ? "expected " + expected : "missing; expected " + expected);
    return *v;
  }

  double number_or(const std::string& key, double fallback, const std::string& expected) const {
    return has(key) ? number(key, expected) : fallback;
  }

  double positive(const std::string& key, const std::string& expected) const {
    const double v = number(key, expected);
    if (!(v > 0.0)) fail(key, "expected " + expected + " greater than 0");
    return v;
  }

  std::vector<std::string> strings(const std::string& key, const std::string& expected) const {
    const toml::array* a = table_[key].as_array();
    if (!a) fail(key, "expected " + expected);
    std::vector<std::string> out;
    for (const toml::node& n : *a) {
      const auto v = n.value<std::string>();
      if (!v || v->empty()) fail(key, "expected " + expected);
      out.push_back(*v);
    }
    return out;
  }

  Eigen::Vector3d vector3_or(const std::string& key, const Eigen::Vector3d& fallback) const {
    if (!has(key)) return fallback;
    const toml::array* a = table_[key].as_array();
    if (!a || a->size() != 3) fail(key, "expected an array of 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      const auto x = (*a)[static_cast<size_t>(i)].value<double>();
      if (!x) fail(key, "expected an array of 3 numbers");
      v[i] = *x;
    }
    return v;
  }

 private:
  const std::filesystem::path& file_;
  const toml::table& table_;
  std::string where_;
};

}  // namespace nurbsd::machine
