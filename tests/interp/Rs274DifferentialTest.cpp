// nurbsd against LinuxCNC's own interpreter (rs274, Debian's linuxcnc-uspace, installed by
// tools/install-deps.sh) on random programs: the same program through both, every step compared
// (CanonTrace). A difference prints its seed and the program; NURBSD_DIFF_SEED=n replays one.

#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "CanonTrace.hpp"
#include "RandomProgram.hpp"
#include "interp/GcodeInterpreter.hpp"

namespace nurbsd::interp::test {
namespace {

namespace fs = std::filesystem;

std::string rs274_output(const fs::path& dir, const fs::path& program) {
  std::string command = "cd '" + dir.string() + "' && '" NURBSD_RS274 "' -g '" + program.string() + "' 2>/dev/null";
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

}  // namespace
}  // namespace nurbsd::interp::test
