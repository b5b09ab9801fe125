# The daemon frame and its DDS contract.
#   unit:        in-process (state machine, program paths, DDS channel round trips on loopback)
#   integration: processes (nurbsd-scripted and nurbsctl, driven by an independent Python client)
# Every DDS test runs on the loopback interface, in a domain of its own (see dds_domain below),
# under a discovery tag of its process (so runs from other checkouts on this host stay apart).

add_library(nurbsd_scripted_executor STATIC ScriptedJobExecutor.cpp)
target_link_libraries(nurbsd_scripted_executor PUBLIC nurbsd_daemon)

add_executable(nurbsd-scripted scripted_nurbsd_main.cpp)
target_link_libraries(nurbsd-scripted PRIVATE nurbsd_scripted_executor)

# Cyclone DDS on lo only: lo has no multicast, so discovery goes unicast to localhost.
set(NURBSD_DDS_LOOPBACK
  "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>")

add_executable(test_daemon_frame
  JobStateMachineTest.cpp
  ProgramPathTest.cpp
  FeedOverrideTest.cpp
  JobDaemonTest.cpp
  JobWatchTest.cpp
)
target_link_libraries(test_daemon_frame PRIVATE nurbsd_scripted_executor nurbsctl_view GTest::gtest_main)
gtest_discover_tests(test_daemon_frame PROPERTIES LABELS unit)

# Each test case uses a DDS domain of its own (written in the test), so cases run in parallel.
add_executable(test_dds_channel DdsChannelTest.cpp SampleCheckTest.cpp)
target_link_libraries(test_dds_channel PRIVATE nurbsd_dds GTest::gtest_main)
# The generated C types, to send samples the wrapper would refuse to send.
target_include_directories(test_dds_channel PRIVATE $<TARGET_PROPERTY:nurbsd_dds_types,INTERFACE_INCLUDE_DIRECTORIES>)
add_dependencies(test_dds_channel nurbsd_dds_types_generate)
gtest_discover_tests(test_dds_channel PROPERTIES LABELS unit ENVIRONMENT "CYCLONEDDS_URI=${NURBSD_DDS_LOOPBACK}")

# Process tests: an independent client on the Cyclone DDS Python binding against the daemon.
set(python ${NURBSD_VENV}/bin/python)
set(dds_domain 60)
foreach(case commands two_daemons status_rate shutdown nurbsctl krl)
  add_test(NAME daemon_${case}
    COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/test_daemon_${case}.py
      --daemon $<TARGET_FILE:nurbsd-scripted> --nurbsctl $<TARGET_FILE:nurbsctl> --nurbsd $<TARGET_FILE:nurbsd>
      --domain ${dds_domain})
  set_tests_properties(daemon_${case} PROPERTIES LABELS integration TIMEOUT 120
    ENVIRONMENT "CYCLONEDDS_URI=${NURBSD_DDS_LOOPBACK};PYTHONDONTWRITEBYTECODE=1")
  math(EXPR dds_domain "${dds_domain} + 1")
endforeach()

if(NURBSD_BENCHMARKS)
  add_executable(bench_dds_round_trip DdsRoundTripBench.cpp)
  target_link_libraries(bench_dds_round_trip PRIVATE nurbsd_dds benchmark::benchmark)
endif()

# tools/run-job (what the main job runs once the motion pipeline is wired), on the stand-in.
add_test(NAME run_job_script
  COMMAND ${PROJECT_SOURCE_DIR}/tools/run-job ${CMAKE_CURRENT_SOURCE_DIR}/jobs/frame-only.toml
    ${CMAKE_CURRENT_SOURCE_DIR}/jobs/square.ngc)
set_tests_properties(run_job_script PROPERTIES LABELS integration TIMEOUT 60
  ENVIRONMENT "NURBSD_DAEMON=$<TARGET_FILE:nurbsd-scripted>;NURBSD_CTL=$<TARGET_FILE:nurbsctl>;NURBSD_SCRIPTED_LINE_MS=20"
  PASS_REGULAR_EXPRESSION "run-job-test square.ngc: done after [0-9.]+ s, 100.0 % of the path, last line 4")

if(NURBSD_FUZZ)
  add_executable(fuzz_daemon_command DaemonCommandFuzz.cpp)
  target_compile_options(fuzz_daemon_command PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_daemon_command PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_daemon_command PRIVATE nurbsd_scripted_executor)
endif()

# The motion pipeline in-process: gantry-xyz, simulated drives on the loopback bus, the real-time loop.
add_executable(motion_executor_tests MotionExecutorTest.cpp)
target_link_libraries(motion_executor_tests PRIVATE nurbsd_motion GTest::gtest_main)
target_compile_definitions(motion_executor_tests PRIVATE NURBSD_GANTRY_TOML="${PROJECT_SOURCE_DIR}/machines/gantry-xyz.toml")
gtest_discover_tests(motion_executor_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# A sample program through the shipped nurbsd --bus sim and nurbsctl run, as README gives the main job.
function(run_job_test name machine program expected)
  add_test(NAME ${name} COMMAND ${PROJECT_SOURCE_DIR}/tools/run-job ${PROJECT_SOURCE_DIR}/machines/${machine}.toml
    ${PROJECT_SOURCE_DIR}/machines/samples/${program})
  set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT 90
    ENVIRONMENT "NURBSD_DAEMON=$<TARGET_FILE:nurbsd>;NURBSD_CTL=$<TARGET_FILE:nurbsctl>"
    PASS_REGULAR_EXPRESSION "${machine} ${program}: done after [0-9.]+ s, 100.0 % of the path, ${expected}.*nurbsd real-time loop: [0-9]+ cycles, [0-9]+ overruns, [0-9]+ starved")
endfunction()
run_job_test(run_job_simulated_drives gantry-xyz sample-mix.ngc "last line 21")
# A KRL job (.src: PTP, LIN, CIRC, WAIT, SPLINE) on the KR6 driven over CAN.
run_job_test(run_job_krl_kr6 kr6r900-can kr6-sample.src "last line 23")

# The KR6 in the daemon: LOAD's dry run refuses the joints' travel and the wrist singularity before
# motion; the real-time follower solves each setpoint with the orientation it carries.
add_executable(dry_run_joint_tests DryRunJointLimitsTest.cpp SetpointFollowerOrientationTest.cpp)
target_link_libraries(dry_run_joint_tests PRIVATE nurbsd_motion GTest::gtest_main)
target_compile_definitions(dry_run_joint_tests PRIVATE NURBSD_KR6_TOML="${PROJECT_SOURCE_DIR}/machines/kr6r900.toml")
gtest_discover_tests(dry_run_joint_tests PROPERTIES LABELS unit)

# The fail-safe of the motion pipeline in-process: drives disabled at start, planner failures through
# the test hook, a drive leaving Operation enabled by itself.
add_executable(executor_failsafe_tests ExecutorFailSafeTest.cpp)
target_link_libraries(executor_failsafe_tests PRIVATE nurbsd_motion GTest::gtest_main)
target_compile_definitions(executor_failsafe_tests PRIVATE NURBSD_GANTRY_TOML="${PROJECT_SOURCE_DIR}/machines/gantry-xyz.toml")
gtest_discover_tests(executor_failsafe_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
