#pragma once
// spdlog to stdout in a form journald keeps: under systemd (JOURNAL_STREAM set) each line starts
// with its syslog priority "<N>" and carries no timestamp (the journal adds one); on a terminal
// lines carry time and level.
namespace nurbsd::daemon {

void log_to_stdout_for_journald();

}  // namespace nurbsd::daemon
