# Unit tests of the daemon (tools/nurbsd) and of nurbsctl's job watch, in-process.
add_executable(test_daemon_frame
  JobStateMachineTest.cpp
  ProgramPathTest.cpp
  FeedOverrideTest.cpp
  JobDaemonTest.cpp
  JobWatchTest.cpp
  OperatorStatesTest.cpp
)
target_link_libraries(test_daemon_frame PRIVATE nurbsd_scripted_executor nurbsctl_view GTest::gtest_main)
nurbsd_unit_tests(test_daemon_frame)

# The motion pipeline in-process: gantry-xyz, simulated drives on the loopback bus, the real-time loop.
add_executable(motion_executor_tests MotionExecutorTest.cpp)
target_link_libraries(motion_executor_tests PRIVATE nurbsd_simulated_drives GTest::gtest_main)
target_compile_definitions(motion_executor_tests PRIVATE NURBSD_GANTRY_TOML="${PROJECT_SOURCE_DIR}/machines/gantry-xyz.toml")
nurbsd_unit_tests(motion_executor_tests PROPERTIES DISCOVERY_TIMEOUT 30)

# The machine codes in a job on the gantry's simulated drives (spindle node 5, I/O node 6), with the
# operator's verbs at a program stop. Waits on a real-time loop's timing: alone.
add_executable(machine_codes_job_tests MachineCodesJobTest.cpp RunFromLineToolTest.cpp RunFromLineKeptOffsetTest.cpp
               DryRunKeptToolTest.cpp)
target_link_libraries(machine_codes_job_tests PRIVATE nurbsd_simulated_drives GTest::gtest_main)
target_compile_definitions(machine_codes_job_tests PRIVATE NURBSD_GANTRY_TOML="${PROJECT_SOURCE_DIR}/machines/gantry-xyz.toml")
nurbsd_unit_tests(machine_codes_job_tests PROPERTIES RUN_SERIAL TRUE DISCOVERY_TIMEOUT 30)

# The operator's verbs (e-stop, jogs, MDI, run from a line, soft limits) in-process on the gantry and the KR6.
add_executable(operator_verbs_tests OperatorVerbsTest.cpp RunFromKrlLineTest.cpp JogTurnKr6Test.cpp)
target_link_libraries(operator_verbs_tests PRIVATE nurbsd_simulated_drives GTest::gtest_main)
target_compile_definitions(operator_verbs_tests PRIVATE NURBSD_GANTRY_TOML="${PROJECT_SOURCE_DIR}/machines/gantry-xyz.toml"
  NURBSD_KR6_TOML="${PROJECT_SOURCE_DIR}/machines/kr6r900-can.toml" NURBSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Counts cycles of a real real-time loop (e-stop within two): alone, so no other test starves it.
nurbsd_unit_tests(operator_verbs_tests PROPERTIES RUN_SERIAL TRUE DISCOVERY_TIMEOUT 30)
# The KR6's: how far a kept-alive jog goes in wall time is a Release figure (ASan slows the loop), so
# these run on the Release build too.
add_executable(operator_verbs_kr6_tests OperatorVerbsKr6Test.cpp)
target_link_libraries(operator_verbs_kr6_tests PRIVATE nurbsd_simulated_drives GTest::gtest_main)
target_compile_definitions(operator_verbs_kr6_tests PRIVATE NURBSD_KR6_TOML="${PROJECT_SOURCE_DIR}/machines/kr6r900-can.toml")
nurbsd_unit_tests(operator_verbs_kr6_tests RELEASE_TOO PROPERTIES RUN_SERIAL TRUE DISCOVERY_TIMEOUT 30)

# The KR6 in the daemon: LOAD's dry run refuses the joints' travel and the wrist singularity before
# motion; the real-time follower solves each setpoint with the orientation it carries.
add_executable(dry_run_joint_tests DryRunJointLimitsTest.cpp SetpointFollowerOrientationTest.cpp DryRunSubroutineFilesTest.cpp)
target_link_libraries(dry_run_joint_tests PRIVATE nurbsd_motion GTest::gtest_main)
target_compile_definitions(dry_run_joint_tests PRIVATE NURBSD_KR6_TOML="${PROJECT_SOURCE_DIR}/machines/kr6r900.toml"
                                                       NURBSD_GANTRY_TOML="${PROJECT_SOURCE_DIR}/machines/gantry-xyz.toml")
nurbsd_unit_tests(dry_run_joint_tests)

# The fail-safe of the motion pipeline in-process: drives disabled at start, planner failures through
# the test hook, a drive leaving Operation enabled by itself.
add_executable(executor_failsafe_tests ExecutorFailSafeTest.cpp)
target_link_libraries(executor_failsafe_tests PRIVATE nurbsd_simulated_drives GTest::gtest_main)
target_compile_definitions(executor_failsafe_tests PRIVATE NURBSD_GANTRY_TOML="${PROJECT_SOURCE_DIR}/machines/gantry-xyz.toml")
nurbsd_unit_tests(executor_failsafe_tests PROPERTIES DISCOVERY_TIMEOUT 30)
