#include "tools/nurbsd/MdiSession.hpp"

#include <cctype>
#include <charconv>
#include <regex>

#include <fmt/format.h>

namespace nurbsd::daemon {

namespace {

std::string trim(std::string s) {
  const auto first = s.find_first_not_of(' ');
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(' ') - first + 1);
}

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// A G-code line without comments, upper case.
std::string code_of(const std::string& line) {
  std::string out;
  int depth = 0;
  for (char c : line) {
    if (c == ';' && depth == 0) break;
    if (c == '(') ++depth;
    else if (c == ')' && depth > 0) --depth;
    else if (depth == 0) out += char(std::toupper(static_cast<unsigned char>(c)));
  }
  return out;
}

// The modal group of a G code that stays in force, or "" for one that does not.
std::string group_of(const std::string& g) {
  if (g == "G20" || g == "G21") return "units";
  if (g == "G90" || g == "G91") return "distance";
  if (g == "G90.1" || g == "G91.1") return "arc distance";
  if (g == "G17" || g == "G18" || g == "G19") return "plane";
  if (g.starts_with("G54") || g.starts_with("G55") || g.starts_with("G56") || g.starts_with("G57") ||
      g.starts_with("G58") || g.starts_with("G59"))
    return "work offset";
  if (g == "G40" || g == "G41" || g == "G42" || g == "G41.1" || g == "G42.1") return "cutter comp";
  if (g == "G43" || g == "G49") return "tool length";
  if (g == "G61" || g == "G64") return "path";
  if (g == "G0" || g == "G1" || g == "G2" || g == "G3") return "motion";
  return {};
}

// "G1" and "G01" are one code: the number without leading zeros.
std::string canonical(char letter, const std::string& number) {
  double v = 0.0;
  std::from_chars(number.data(), number.data() + number.size(), v);
  std::string text = fmt::format("{:g}", v);
  return std::string(1, letter) + text;
}

}  // namespace

std::vector<std::string> mdi_lines(const std::string& argument) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin <= argument.size()) {
    const std::size_t end = std::min(argument.find('|', begin), argument.size());
    if (std::string line = trim(argument.substr(begin, end - begin)); !line.empty()) out.push_back(std::move(line));
    begin = end + 1;
  }
  return out;
}

bool MdiSession::cutter_comp_on() const {
  const auto it = groups_.find("cutter comp");
  return it != groups_.end() && !it->second.starts_with("G40");
}

std::size_t MdiSession::carried_lines() const { return krl_ ? 1 + assignments_.size() : 1; }

std::string MdiSession::modal_text() const {
  std::string out;
  if (krl_) {
    for (const auto& a : assignments_) out += (out.empty() ? "" : "\n") + a;
    return out;
  }
  // In the order RS274/NGC executes them: units before anything that takes a length.
  // Not cutter compensation: a line cannot carry it with the codes LinuxCNC refuses under it (G54.., G61/G64).
  for (const char* g : {"units", "distance", "arc distance", "plane", "work offset", "tool length", "path", "motion", "feed"}) {
    if (auto it = groups_.find(g); it != groups_.end()) out += (out.empty() ? "" : " ") + it->second;
  }
  return out;
}

MdiSession::Program MdiSession::program(const std::string& argument) const {
  const std::vector<std::string> lines = mdi_lines(argument);
  if (lines.empty()) return {{}, "mdi: no program line given"};
  std::string text;
  if (krl_) {
    text = "DEF mdi()\n";
    for (const auto& a : assignments_) text += a + "\n";
  } else {
    text = modal_text() + "\n";
  }
  for (const auto& l : lines) text += l + "\n";
  if (krl_) text += "END\n";
  return {{krl_ ? "mdi.src" : "mdi", {}, std::move(text)}, {}};
}

std::string MdiSession::locate(const std::string& error) const {
  static const std::regex at(R"(^(mdi(?:\.src)?):(\d+):)");
  std::smatch m;
  if (!std::regex_search(error, m, at)) return "mdi: " + error;
  const long line = std::stol(m[2].str()) - long(carried_lines());
  if (line < 1) return "mdi: in the modal state carried from the MDI before (" + modal_text() + "): " + error;
  return fmt::format("{}:{}:{}", m[1].str(), line, error.substr(std::size_t(m.length(0))));
}

void MdiSession::accept(const std::string& argument) {
  for (const std::string& line : mdi_lines(argument)) {
    if (krl_) {
      // `$NAME = value` (also `$NAME.FIELD = value`): the last assignment of a name holds.
      static const std::regex assignment(R"(^\s*(\$[A-Za-z_][A-Za-z0-9_.\[\]]*)\s*=)");
      std::smatch m;
      if (!std::regex_search(line, m, assignment)) continue;
      const std::string name = upper(m[1].str());
      std::erase_if(assignments_, [&](const std::string& a) {
        std::smatch n;
        return std::regex_search(a, n, assignment) && upper(n[1].str()) == name;
      });
      assignments_.push_back(trim(line.substr(0, line.find(';'))));
      continue;
    }
    const std::string code = code_of(line);
    static const std::regex word(R"(([A-Z])\s*([-+]?(?:\d+\.?\d*|\.\d+)))");
    std::string pending;  // a code whose argument word (G43 H, G64 P) may follow on its line
    for (auto it = std::sregex_iterator(code.begin(), code.end(), word); it != std::sregex_iterator(); ++it) {
      const char letter = (*it)[1].str()[0];
      const std::string number = (*it)[2].str();
      if (letter == 'F') {
        groups_["feed"] = "F" + number;
        continue;
      }
      if ((letter == 'H' && pending == "tool length") || (letter == 'P' && pending == "path") ||
          (letter == 'D' && pending == "cutter comp")) {
        groups_[pending] += " " + std::string(1, letter) + number;
        continue;
      }
      if (letter != 'G') continue;
      const std::string g = canonical('G', number);
      pending = group_of(g);
      if (!pending.empty()) groups_[pending] = g;
    }
  }
}

}  // namespace nurbsd::daemon
