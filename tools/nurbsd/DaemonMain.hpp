#pragma once
// The nurbsd process: command line, machine file (parsed here, once, into the description every
// part receives), DDS loop, status at 25 Hz and on every change, SIGTERM/SIGINT -> orderly stop.
// The executor comes from `make_executor`, so the motion pipeline (and, in nurbsd-sim, simulated
// drives) is plugged in by the program's main().
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "tools/machine-file/MachineFile.hpp"
#include "tools/nurbsd/BusSpec.hpp"
#include "tools/nurbsd/JobExecutor.hpp"

namespace nurbsd::daemon {

struct DaemonOptions {
  std::filesystem::path machine_file;
  std::shared_ptr<const machine::MachineFile> machine;  // its description; `name` is the DDS key
  BusSpec bus;
  std::filesystem::path programs;
};

// Makes the executor for the machine and bus, or returns nullptr and says why in `error`.
using ExecutorFactory = std::function<std::unique_ptr<JobExecutor>(const DaemonOptions&, std::string& error)>;

int run_daemon(int argc, char** argv, const ExecutorFactory& make_executor);

}  // namespace nurbsd::daemon
