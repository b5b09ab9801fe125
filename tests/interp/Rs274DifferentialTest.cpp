// nurbsd against LinuxCNC's own interpreter (rs274, Debian's linuxcnc-uspace, installed by
// tools/install-deps.sh) on random programs: the same program through both, every step compared
// (CanonTrace). A difference prints its seed and the program; NURBSD_DIFF_SEED=n replays one.

#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "CanonTrace.hpp"
#include "RandomContour.hpp"
#include "RandomProgram.hpp"
#include "interp/GcodeInterpreter.hpp"
#include "interp/ToolTableFile.hpp"

namespace nurbsd::interp::test {
namespace {

namespace fs = std::filesystem;

std::string rs274_output(const fs::path& dir, const fs::path& program) {
  // HOME: rs274 keeps its tool table in $HOME/.tool.mmap, shared by every rs274 of that HOME.
  std::string command = "cd '" + dir.string() + "' && HOME='" + dir.string() + "' '" NURBSD_RS274 "' -g '" + program.string() + "' 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return {};
  std::string out;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) out.append(buffer.data(), n);
  return out;
}

std::vector<CanonStep> nurbsd_steps(const std::string& program, std::string& error) {
  std::istringstream in(program);
  InterpreterSettings settings;
  settings.parameter_unit_mm = 25.4;  // rs274 without an INI file keeps its parameters in inches
  GcodeInterpreter interpreter(in, "random.ngc", settings);
  std::vector<CanonStep> steps;
  try {
    while (auto block = interpreter.next_block())
      if (auto step = canon_step(*block)) steps.push_back(*step);
  } catch (const ProgramError& e) {
    error = e.what();
  }
  return steps;
}

TEST(Rs274Differential, RandomProgramsMoveAsLinuxCncMovesThem) {
  ASSERT_TRUE(fs::exists(NURBSD_RS274)) << NURBSD_RS274 << " is missing: run tools/install-deps.sh (linuxcnc-uspace)";
  const fs::path dir = fs::temp_directory_path() / ("nurbsd-rs274-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  unsigned first = 1, count = 60;
  if (const char* s = std::getenv("NURBSD_DIFF_SEED")) {
    first = static_cast<unsigned>(std::strtoul(s, nullptr, 10));
    count = 1;
  }
  int differences = 0;
  for (unsigned seed = first; seed < first + count && differences < 3; ++seed) {
    const std::string program = RandomProgram(seed).generate();
    const fs::path file = dir / "random.ngc";
    std::ofstream(file) << program;
    std::istringstream peer(rs274_output(dir, file));
    std::vector<CanonStep> expected = parse_canon(peer);
    std::string error;
    std::vector<CanonStep> got = nurbsd_steps(program, error);
    std::optional<std::string> difference = compare_steps(expected, got);
    if (!error.empty() || difference) {
      ++differences;
      ADD_FAILURE() << "seed " << seed << " (NURBSD_DIFF_SEED=" << seed << " replays it): "
                    << (error.empty() ? *difference : error) << "\n" << program;
    }
  }
  fs::remove_all(dir);
}

struct PeerRun {
  std::string output;
  std::string error;       // rs274's error sentence, when it refused the program
  std::string error_line;  // ... and the line it refused
};

// A program's line, as rs274 prints the line it refused.
std::string line_of(const std::string& program, int line_number) {
  std::istringstream in(program);
  std::string line;
  for (int i = 0; i < line_number && std::getline(in, line); ++i) {}
  return line;
}

// rs274 with its options (a tool table -t, an INI file -i); its stderr ends with the error sentence
// and the line it was on.
PeerRun rs274_run(const fs::path& dir, const std::string& options, const fs::path& program) {
  const fs::path errors = dir / "stderr.txt";
  std::string command = "cd '" + dir.string() + "' && HOME='" + dir.string() + "' '" NURBSD_RS274 "' " + options + " -g '" +
                        program.string() + "' 2>'" + errors.string() + "'";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  PeerRun run;
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) run.output.append(buffer.data(), n);
  const int status = ::pclose(pipe.release());
  if (status != 0) {
    std::ifstream in(errors);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    run.error = lines.size() >= 2 ? lines[lines.size() - 2] : "rs274 failed";
    run.error_line = lines.empty() ? "" : lines.back();
  }
  return run;
}

// Cutter compensation on random contours: every compensated end point and arc centre as rs274's,
// and a contour that gouges refused by both at the same line, with LinuxCNC's sentence.
// NURBSD_COMP_SEED=n replays one (or starts a soak of NURBSD_COMP_COUNT contours).
TEST(Rs274Differential, CompensatedContoursMatchLinuxCnc) {
  ASSERT_TRUE(fs::exists(NURBSD_RS274)) << NURBSD_RS274 << " is missing: run tools/install-deps.sh (linuxcnc-uspace)";
  const fs::path dir = fs::temp_directory_path() / ("nurbsd-rs274-comp-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path table = dir / "tool.tbl";
  std::ofstream(table) << fmt::format("T1 P1 D{:.6f} Z0 ;the contour cutter\n",
                                      RandomContour::tool1_diameter_mm / rs274_machine_unit_mm);
  InterpreterSettings settings;
  settings.parameter_unit_mm = rs274_machine_unit_mm;
  settings.tools = read_tool_table_file(table, rs274_machine_unit_mm).value().tools;
  unsigned first = 1, count = 150;
  if (const char* s = std::getenv("NURBSD_COMP_SEED")) {
    first = static_cast<unsigned>(std::strtoul(s, nullptr, 10));
    count = 1;
  }
  if (const char* n = std::getenv("NURBSD_COMP_COUNT")) count = static_cast<unsigned>(std::strtoul(n, nullptr, 10));
  int differences = 0, refused = 0, steps = 0, contours = 0;
  for (unsigned seed = first; seed < first + count && differences < 3; ++seed, ++contours) {
    const std::string program = RandomContour(seed).generate();
    const fs::path file = dir / "contour.ngc";
    std::ofstream(file) << program;
    const PeerRun peer = rs274_run(dir, "-t '" + table.string() + "'", file);
    std::istringstream peer_out(peer.output);
    std::vector<CanonStep> expected = parse_canon(peer_out);
    std::istringstream in(program);
    GcodeInterpreter interpreter(in, "contour.ngc", settings);
    std::vector<CanonStep> got;
    std::string error, error_line;
    try {
      while (auto block = interpreter.next_block())
        if (auto step = canon_step(*block)) got.push_back(*step);
    } catch (const ProgramError& e) {
      error = e.what();
      error_line = line_of(program, e.where().line);
    }
    std::optional<std::string> difference = compare_steps(expected, got);
    if (!peer.error.empty()) ++refused;
    steps += static_cast<int>(expected.size());
    std::string problem;
    if (peer.error.empty() && !error.empty()) problem = "rs274 ran it, nurbsd refused: " + error;
    else if (!peer.error.empty() && error.empty()) problem = "rs274 refused it (" + peer.error + "), nurbsd ran it";
    // A compensation refusal in LinuxCNC's words; others (an arc's radii) in nurbsd's own.
    else if (!peer.error.empty() && error.find("cutter compensation: ") != std::string::npos &&
             error.find(peer.error) == std::string::npos)
      problem = "both refused, but rs274 says \"" + peer.error + "\" and nurbsd " + error;
    else if (error_line != peer.error_line)
      problem = "both refused, rs274 at \"" + peer.error_line + "\", nurbsd at \"" + error_line + "\"";
    else if (difference) problem = *difference;
    if (!problem.empty()) {
      ++differences;
      ADD_FAILURE() << "seed " << seed << " (NURBSD_COMP_SEED=" << seed << " replays it): " << problem << "\n" << program;
    }
  }
  std::cout << "[ compared ] " << contours << " contours, " << steps << " canonical steps, " << refused
            << " refused by both at the same line\n";
  fs::remove_all(dir);
}

// Subroutine files (LinuxCNC's SUBROUTINE_PATH, nurbsd's subroutine_path): programs that call them,
// from loops, from each other and with M98, run by rs274 with an INI file naming the folder; every
// step and message compared, and the programs LinuxCNC refuses refused by both. Debian 12's rs274
// (2.9.0~pre1, 2023) predates LinuxCNC #3880: it runs a definition inside a file's subroutine and a
// call from one to a subroutine later in its file, which LinuxCNC now refuses; those two are judged
// by the suite's nested-sub-error and nested-sub-in-file-error (LinuxCncSuiteTest) instead.
TEST(Rs274Differential, SubroutineFilesRunAsLinuxCncRunsThem) {
  ASSERT_TRUE(fs::exists(NURBSD_RS274)) << NURBSD_RS274 << " is missing: run tools/install-deps.sh (linuxcnc-uspace)";
  const fs::path dir = fs::temp_directory_path() / ("nurbsd-rs274-subs-" + std::to_string(::getpid()));
  fs::create_directories(dir / "subs");
  std::ofstream(dir / "test.ini") << "[RS274NGC]\nSUBROUTINE_PATH=subs\n";
  const std::map<std::string, std::string> files = {
      {"square.ngc", "(the square's side is #1)\no<square> sub\n(DEBUG,square at line #<_line> side #1)\n"
                     "G91 G1 X#1\nG1 Y#1\nG1 X-#1\nG1 Y-#1\nG90\no<square> endsub [#1 * 4]\nM2\n"},
      {"arcs.ngc", "o<arcs> sub\nG2 X[#1 + 10] Y#2 I5 J0\no<square> call [#3]\n(DEBUG,arcs got #<_value>)\n"
                   "o1 if [#3 GT 1]\no<arcs> return [#3]\no1 endif\nG1 X0 Y0\no<arcs> endsub\nM2\n"},
      {"100.ngc", "O100\nG91 G1 Z-1\nG90\nM99\n"},
      {"nosub.ngc", "o<other> sub\no<other> endsub\nM2\n"},
      {"withhelper.ngc", "o<beside> sub\nG1 X8\no<beside> endsub\no<withhelper> sub\no<beside> call\n"
                         "o<withhelper> endsub\nM2\n"},
  };
  for (const auto& [name, text] : files) std::ofstream(dir / "subs" / name) << text;
  struct Case {
    std::string program;
    bool refused;
  };
  const std::vector<Case> cases = {
      {"G21 F600\nG0 X0 Y0\no<square> call [5]\n(DEBUG,perimeter #<_value> line #<_line>)\n"
       "o1 repeat [3]\no<square> call [#<_value> / 10]\no1 endrepeat\nG0 X20\no<arcs> call [20] [0] [2]\n"
       "(DEBUG,returned #<_value>)\no<arcs> call [20] [0] [0.5]\nM98 P100 L2\nG1 X1\nM2\n", false},
      {"G21 F600\no2 while [#<_value> LT 40]\no<square> call [#<_value> + 3]\no2 endwhile\nM2\n", false},
      {"G21\no<missing> call\nM2\n", true},
      {"G21\no<nosub> call\nM2\n", true},
      {"G21 F600\no<withhelper> call\nM2\n", true},
  };
  InterpreterSettings settings;
  settings.parameter_unit_mm = rs274_machine_unit_mm;
  settings.subroutine_path = SubroutinePath({dir / "subs"});
  int steps = 0;
  for (const Case& c : cases) {
    const fs::path file = dir / "main.ngc";
    std::ofstream(file) << c.program;
    const PeerRun peer = rs274_run(dir, "-i test.ini", file);
    EXPECT_EQ(!peer.error.empty(), c.refused) << "rs274: " << peer.error << "\n" << c.program;
    std::istringstream peer_out(peer.output);
    const std::vector<CanonStep> expected = parse_canon(peer_out);
    std::istringstream in(c.program);
    GcodeInterpreter interpreter(in, "main.ngc", settings);
    std::vector<CanonStep> got;
    std::string error;
    try {
      while (auto block = interpreter.next_block())
        if (auto step = canon_step(*block)) got.push_back(*step);
    } catch (const ProgramError& e) {
      error = e.what();
    }
    EXPECT_EQ(!error.empty(), c.refused) << "nurbsd: " << error << "\n" << c.program;
    if (auto difference = compare_steps(expected, got)) ADD_FAILURE() << *difference << "\n" << c.program;
    steps += static_cast<int>(expected.size());
  }
  std::cout << "[ compared ] " << cases.size() << " programs with subroutine files, " << steps << " canonical steps\n";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nurbsd::interp::test
