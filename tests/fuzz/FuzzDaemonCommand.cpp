// libFuzzer: any sequence of commands a client can send, through the daemon's decisions with
// the stand-in executor and a real program directory. Nothing may crash, and a refused
// command never moves the job state.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include <spdlog/spdlog.h>

#include "hal/dds/SampleCheck.hpp"
#include "tests/integration/ScriptedJobExecutor.hpp"
#include "tests/tools/nurbsd/TempDirectory.hpp"
#include "tools/nurbsd/JobDaemon.hpp"

namespace {

const nurbsd::daemon::test::TempDirectory& programs() {
  static const nurbsd::daemon::test::TempDirectory temp;
  return temp;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spdlog::set_level(spdlog::level::off);
  const auto& temp = programs();
  temp.write("programs/a.ngc", "G1 X1\nG1 X2\n");
  temp.write("programs/fault.ngc", "G1 X1\n(scripted-fault: drive 1)\n");
  temp.write("programs/empty.ngc", "");
  temp.write("secret.ngc", "G1 Z-1\n");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace nurbsd;
  using namespace nurbsd::daemon;
  test::ScriptedJobExecutor executor(std::chrono::milliseconds(1));
  JobDaemon daemon("fuzz", ProgramPath(programs().path() / "programs"), executor);
  // One command per line: "verb argument".
  std::string_view input(reinterpret_cast<const char*>(data), size);
  std::uint64_t id = 0;
  while (!input.empty()) {
    const std::string_view line = input.substr(0, input.find('\n'));
    input.remove_prefix(std::min(input.size(), line.size() + 1));
    const std::size_t space = line.find(' ');
    hal::CommandSample command{"fuzz", ++id, std::string(line.substr(0, space)),
                               space == std::string_view::npos ? std::string() : std::string(line.substr(space + 1)),
                               "fuzzer", 0, "fuzzer"};
    if (!hal::command_problem(command).empty()) continue;  // the channel refuses these before the daemon
    const JobState before = daemon.state();
    const hal::Verdict verdict = daemon.handle(command);
    if (!verdict.accepted && daemon.state() != before) std::abort();
    if (verdict.message.empty()) std::abort();
    daemon.poll();
    if (!hal::status_problem(daemon.status()).empty()) std::abort();
  }
  daemon.shutdown();
  return 0;
}
