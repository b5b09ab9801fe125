#include "interp/ParameterFile.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

#include "interp/ParameterTable.hpp"
#include "interp/ReplaceFile.hpp"

namespace nurbsd::interp {

std::map<int, double> read_parameter_file(const std::filesystem::path& file) {
  std::map<int, double> parameters;
  std::ifstream in(file);
  if (!in) {
    if (!std::filesystem::exists(file)) return parameters;
    throw ParameterFileError(fmt::format("{}: cannot read it", file.string()));
  }
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::string_view s(line);
    if (auto hash = s.find('#'); hash != std::string_view::npos) s = s.substr(0, hash);
    auto skip = [&s] { while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1); };
    skip();
    if (s.empty()) continue;
    int index = 0;
    double value = 0;
    auto [after_index, ec1] = std::from_chars(s.data(), s.data() + s.size(), index);
    if (ec1 != std::errc() || !ParameterTable::valid(index))
      throw ParameterFileError(fmt::format("{}:{}: expected a parameter number from {} to {}", file.string(), number,
                                           ParameterTable::first, ParameterTable::last));
    s.remove_prefix(static_cast<std::size_t>(after_index - s.data()));
    skip();
    auto [after_value, ec2] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec2 != std::errc() || !std::isfinite(value))
      throw ParameterFileError(fmt::format("{}:{}: expected the value of #{}", file.string(), number, index));
    s.remove_prefix(static_cast<std::size_t>(after_value - s.data()));
    skip();
    if (!s.empty()) throw ParameterFileError(fmt::format("{}:{}: unexpected text after #{}'s value", file.string(), number, index));
    parameters[index] = value;
  }
  return parameters;
}

void write_parameter_file(const std::filesystem::path& file, const std::map<int, double>& parameters) {
  std::string text = "# nurbsd parameters kept between jobs (LinuxCNC numbering, mm): number value\n";
  for (const auto& [index, value] : parameters) text += fmt::format("{} {:.17g}\n", index, value);
  try {
    replace_file(file, text);
  } catch (const ReplaceFileError& e) {
    throw ParameterFileError(e.what());
  }
}

}  // namespace nurbsd::interp
