# libFuzzer targets (clang only), built when NURBSD_FUZZ is ON (the asan build); tools/run-fuzzers
# runs every fuzz_* executable here for a bounded time.
if(NURBSD_FUZZ)
  add_executable(fuzz_interp FuzzInterpreter.cpp)
  target_compile_options(fuzz_interp PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_interp PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_interp PRIVATE nurbsd_interp)
endif()

# KRL programs (interp/krl) and their curves.
if(NURBSD_FUZZ)
  add_executable(fuzz_krl FuzzKrlInterpreter.cpp)
  target_compile_options(fuzz_krl PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_krl PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_krl PRIVATE nurbsd_interp)
endif()

# The daemon's command handling (tools/nurbsd over the scripted executor).
if(NURBSD_FUZZ)
  add_executable(fuzz_daemon_command FuzzDaemonCommand.cpp)
  target_compile_options(fuzz_daemon_command PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_daemon_command PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_daemon_command PRIVATE nurbsd_scripted_executor)
endif()
