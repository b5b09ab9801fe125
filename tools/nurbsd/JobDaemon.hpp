#pragma once
// What nurbsd does with a command: checks it against the job state, the program directory
// and the argument rules, has the executor do it, and keeps the state the status shows.
// No DDS here: the daemon loop feeds it commands and publishes status().
#include <string>

#include "hal/dds/DdsCommandChannel.hpp"
#include "hal/dds/DdsSamples.hpp"
#include "tools/nurbsd/JobExecutor.hpp"
#include "tools/nurbsd/JobStateMachine.hpp"
#include "tools/nurbsd/ProgramPath.hpp"

namespace nurbsd::daemon {

class JobDaemon {
 public:
  JobDaemon(std::string machine, ProgramPath programs, JobExecutor& executor);

  // Decides one command; every outcome is logged.
  hal::Verdict handle(const hal::CommandSample& command);
  // Asks the executor how the job goes; a reported fault or end moves the state. True when it changed.
  bool poll();
  // Orderly exit: an active job is aborted (controlled stop), then the executor shuts down.
  void shutdown();

  JobState state() const { return job_.state(); }
  // Shown in the status error until the drives are enabled or a job starts (a restart after a crash).
  void set_notice(std::string notice) { notice_ = std::move(notice); }
  hal::StatusSample status() const;

 private:
  hal::Verdict decide(JobVerb verb, const hal::CommandSample& command);
  hal::Verdict act(JobVerb verb, const ExecutorResult& result);

  std::string machine_;
  ProgramPath programs_;
  JobExecutor& executor_;
  JobStateMachine job_;
  ExecutorSnapshot snapshot_;
  std::string program_;  // the loaded program's name
  double feed_override_ = 1.0;
  std::string notice_;
};

}  // namespace nurbsd::daemon
