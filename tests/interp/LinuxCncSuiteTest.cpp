// LinuxCNC's interpreter test suite (tests/interp of LinuxCNC, read in place from the shared
// corpus) as a peer: every in-scope case's program runs through nurbsd's interpreter, and its
// motion is compared step by step with the canonical calls LinuxCNC's rs274 wrote for it in the
// case's `expected`: every traverse, feed and arc end point, arc centre, turn and plane, feed
// rate, dwell and operator message; a case whose test.sh expects rs274 to fail must be refused.
// A case's INI file (rs274 -i) may give only the subroutine directories (LinuxCncIni.hpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "CanonTrace.hpp"
#include "LinuxCncIni.hpp"
#include "interp/GcodeInterpreter.hpp"
#include "interp/ToolTableFile.hpp"

namespace nurbsd::interp::test {
namespace {

namespace fs = std::filesystem;

const fs::path suite_dir = fs::path(NURBSD_CORPUS_DIR) / "linuxcnc-interp";

// The cases left out, each with its reason.
const std::map<std::string, std::string> out_of_scope = {
    {"compile", "builds a C++ program against LinuxCNC's headers: no G-code"},
    {"plug/absolute", "runs LinuxCNC's canterp plug-in interpreter (canonical calls as text), not RS274/NGC"},
    {"plug/filename", "runs LinuxCNC's canterp plug-in interpreter (canonical calls as text), not RS274/NGC"},
    {"plug/relative", "runs LinuxCNC's canterp plug-in interpreter (canonical calls as text), not RS274/NGC"},
    {"abort-hot-comment", "Python in the interpreter (INI [PYTHON])"},
    {"pymove", "Python remaps (INI [PYTHON])"},
    {"python-self", "Python in the interpreter (INI [PYTHON])"},
    {"value-returned", "Python O-word subroutines (INI [PYTHON])"},
    {"iniparam", "INI file parameters #<_ini[...]>"},
    {"iniparam-failassign", "INI file parameters #<_ini[...]>"},
    {"m19", "M19 spindle orientation: needs an oriented spindle (encoder and INI [SPINDLE_0]), refused"},
    {"m98m99/09-disable-fanuc-subs", "INI switch DISABLE_FANUC_STYLE_SUB"},
    {"m98m99/12-M99-endless-main-program", "runs the whole LinuxCNC with a HAL motion logger"},
    {"g33.1", "G33.1 rigid tapping: feed synchronised with the spindle encoder, refused"},
    {"g76", "G76 lathe threading cycle"},
    {"g71-endless-loop", "G71 lathe roughing cycle"},
    {"g71-endless-loop2", "G71 lathe roughing cycle"},
    {"g71-endless-loop_2", "G71 lathe roughing cycle"},
    {"g71-with-g70", "G70/G71 lathe cycles"},
    {"g72-facing", "G72 lathe facing cycle"},
    {"g72-missing-iteration", "G72 lathe facing cycle"},
    {"g84/g17/g98", "G84 tapping: feed synchronised with the spindle encoder, refused"},
    {"g84/g17/g99", "G84 tapping: feed synchronised with the spindle encoder, refused"},
    {"g84/g18/g98", "G84 tapping: feed synchronised with the spindle encoder, refused"},
    {"g84/g18/g99", "G84 tapping: feed synchronised with the spindle encoder, refused"},
    {"g84/g19/g98", "G84 tapping: feed synchronised with the spindle encoder, refused"},
    {"g84/g19/g99", "G84 tapping: feed synchronised with the spindle encoder, refused"},
    {"exists", "an A axis word: nurbsd drives X Y Z only"},
    {"rotation/g53", "an A axis move: nurbsd drives X Y Z only"},
    {"unit-conversion", "A B C axis moves: nurbsd drives X Y Z only"},
    {"g6164", "G64 Q (LinuxCNC's naive-CAM tolerance) is refused: nurbsd fits short-line runs within the "
              "machine's fit tolerance and G64 P"},
    {"g64-r-planner", "G64 R (an option of LinuxCNC's trajectory planner) is refused"},
    {"m98m99/11-main-program-oword", "a shell loop over programs that rs274 must accept or refuse"},
    {"inverse-time-with-comp", "G93 inverse time feed with cutter compensation: refused"},
};

// What the case's test.sh does to rs274's output before comparing it.
struct OutputFilter {
  bool messages_only = false;  // awk '/MESSAGE/ ...'
  bool no_negative_zero = false;  // sed 's/-0\.0000/0.0000/g'
};

OutputFilter filter_of(const fs::path& dir) {
  std::ifstream in(dir / "test.sh");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  return {s.find("/MESSAGE/") != std::string::npos, s.find("s/-0\\.0000/0.0000/g") != std::string::npos};
}

void apply(const OutputFilter& filter, std::vector<CanonStep>& steps) {
  if (filter.messages_only)
    std::erase_if(steps, [](const CanonStep& s) { return s.kind != CanonStep::Kind::message; });
  if (filter.no_negative_zero)
    for (CanonStep& s : steps)
      for (std::size_t at; (at = s.text.find("-0.0000")) != std::string::npos;) s.text.erase(at, 1);
}

struct ProgramRun {
  fs::path program;
  std::optional<fs::path> tool_table;
  bool refused = false;  // the test expects rs274 to fail
  std::optional<fs::path> ini;
};

// The rs274 runs of a case's test.sh, in order.
std::vector<ProgramRun> runs_of(const fs::path& dir) {
  std::ifstream in(dir / "test.sh");
  std::string line;
  std::vector<ProgramRun> runs;
  static const std::regex rs274(R"((!\s*)?rs274\s+([^|&;]*))");
  while (std::getline(in, line)) {
    if (auto hash = line.find('#'); hash != std::string::npos && line.find("rs274") > hash) continue;
    std::smatch m;
    if (!std::regex_search(line, m, rs274)) continue;
    ProgramRun run;
    run.refused = m[1].matched || line.find("if ! rs274") != std::string::npos;
    std::istringstream words(m[2].str());
    std::string w;
    std::vector<std::string> args;
    while (words >> w) args.push_back(w);
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "-t" && i + 1 < args.size()) run.tool_table = dir / args[++i];
      else if (args[i] == "-i" && i + 1 < args.size()) run.ini = dir / args[++i];
      else if (args[i] == "-n" && i + 1 < args.size()) ++i;
      else if (args[i] == "-g") continue;
      else if (args[i].size() > 4 && args[i].substr(args[i].size() - 4) == ".ngc") run.program = dir / args[i];
    }
    if (!run.program.empty()) runs.push_back(run);
  }
  return runs;
}

std::vector<std::string> suite_cases() {
  std::vector<std::string> names;
  if (!fs::is_directory(suite_dir)) return names;
  for (const auto& entry : fs::recursive_directory_iterator(suite_dir))
    if (entry.path().filename() == "expected")
      names.push_back(fs::relative(entry.path().parent_path(), suite_dir).string());
  std::sort(names.begin(), names.end());
  return names;
}

struct Outcome {
  std::vector<CanonStep> steps;
  std::vector<std::string> errors;  // one per refused run
};

Outcome run_nurbsd(const std::vector<ProgramRun>& runs) {
  Outcome out;
  for (const ProgramRun& run : runs) {
    InterpreterSettings settings;
    settings.parameter_unit_mm = rs274_machine_unit_mm;
    if (run.tool_table) settings.tools = read_tool_table_file(*run.tool_table, rs274_machine_unit_mm).value().tools;
    if (run.ini) settings.subroutine_path = read_linuxcnc_ini(*run.ini, run.ini->parent_path()).subroutine_path;
    std::ifstream program(run.program);
    GcodeInterpreter interpreter(program, run.program.filename().string(), settings);
    try {
      while (auto block = interpreter.next_block())
        if (auto step = canon_step(*block)) out.steps.push_back(*step);
      out.errors.emplace_back();
    } catch (const ProgramError& e) {
      out.errors.emplace_back(e.what());
    }
  }
  return out;
}

class LinuxCncSuite : public ::testing::TestWithParam<std::string> {};

TEST_P(LinuxCncSuite, MotionMatchesRs274) {
  const std::string name = GetParam();
  if (auto skip = out_of_scope.find(name); skip != out_of_scope.end()) GTEST_SKIP() << skip->second;
  const fs::path dir = suite_dir / name;
  std::vector<ProgramRun> runs = runs_of(dir);
  ASSERT_FALSE(runs.empty()) << "no rs274 run found in " << (dir / "test.sh");
  for (const ProgramRun& r : runs) {
    if (!r.ini) continue;
    ASSERT_TRUE(read_linuxcnc_ini(*r.ini, dir).other_settings.empty())
        << "an in-scope case's INI file gives [RS274NGC] SUBROUTINE_PATH only: " << name;
  }
  std::ifstream expected_file(dir / "expected");
  std::vector<CanonStep> expected = parse_canon(expected_file);
  Outcome got = run_nurbsd(runs);
  const OutputFilter filter = filter_of(dir);
  apply(filter, got.steps);
  if (filter.messages_only) apply(filter, expected);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].refused)
      EXPECT_FALSE(got.errors[i].empty()) << runs[i].program.filename() << ": LinuxCNC refuses it, nurbsd ran it";
    else
      EXPECT_TRUE(got.errors[i].empty()) << runs[i].program.filename() << ": LinuxCNC runs it, nurbsd refused: "
                                         << got.errors[i];
  }
  if (auto difference = compare_steps(expected, got.steps)) ADD_FAILURE() << *difference;
}

// The suite's `bad` programs for cutter compensation: each names on its first line the sentence
// LinuxCNC refuses it with; nurbsd must refuse it at the same place with that sentence.
TEST(LinuxCncSuiteBad, CutterCompensationGougesAreRefusedInLinuxCncWords) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(suite_dir / "bad")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("ccomp-", 0) != 0 || entry.path().extension() != ".ngc") continue;
    std::ifstream in(entry.path());
    std::string sentence;
    std::getline(in, sentence);
    ASSERT_FALSE(sentence.empty()) << name;
    sentence.erase(0, 1);  // ";"
    in.seekg(0);
    InterpreterSettings settings;
    settings.parameter_unit_mm = rs274_machine_unit_mm;
    GcodeInterpreter interpreter(in, name, settings);
    try {
      while (interpreter.next_block()) {}
      ADD_FAILURE() << name << ": LinuxCNC refuses it (" << sentence << "), nurbsd ran it";
    } catch (const ProgramError& e) {
      EXPECT_NE(std::string(e.what()).find(sentence), std::string::npos) << name << ": " << e.what();
    }
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

INSTANTIATE_TEST_SUITE_P(Cases, LinuxCncSuite, ::testing::ValuesIn(suite_cases()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace nurbsd::interp::test
