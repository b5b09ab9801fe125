# Unit tests of tools/: the simulated CiA 402 drive on the in-process loopback bus.
add_executable(drive_sim_tests
  Cia402StateMachineTest.cpp
  ConnectionLossTest.cpp
  DriveRecorderTest.cpp
  EdsFileTest.cpp
  FaultInjectionTest.cpp
  MotionTest.cpp
  NmtSlaveTest.cpp
  NodeSetTest.cpp
  PdoMappingTest.cpp
  SdoServerTest.cpp
)
target_link_libraries(drive_sim_tests PRIVATE nurbsd_drive_sim GTest::gtest_main)
target_compile_definitions(drive_sim_tests PRIVATE
  NURBSD_DRIVE_EDS="${PROJECT_SOURCE_DIR}/machines/nurbsd-drive.eds"
  NURBSD_IO_EDS="${PROJECT_SOURCE_DIR}/machines/nurbsd-io.eds")
gtest_discover_tests(drive_sim_tests PROPERTIES LABELS unit)

if(NURBSD_BENCHMARKS)
  # Cost of one CSP cycle of simulated drives (SYNC + one RPDO in, one TPDO out per drive).
  add_executable(bench_drive_sim DriveSimBench.cpp)
  target_link_libraries(bench_drive_sim PRIVATE nurbsd_drive_sim benchmark::benchmark_main)
endif()

# nurbs-plan run as users run it; its CSV measured here.
set(NURBSD_CORPUS "${PROJECT_SOURCE_DIR}/../shared/corpus" CACHE PATH "Folder of real G-code programs for the corpus tests")

# What every nurbs-plan test needs: the executable and the shipped machines.
function(nurbs_plan_test target label)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE nurbsd_machine_file GTest::gtest_main)
  add_dependencies(${target} nurbs-plan)
  target_compile_definitions(${target} PRIVATE
    NURBSD_NURBS_PLAN="$<TARGET_FILE:nurbs-plan>"
    NURBSD_GANTRY_TOML="${PROJECT_SOURCE_DIR}/machines/gantry-xyz.toml"
    NURBSD_KR6_TOML="${PROJECT_SOURCE_DIR}/machines/kr6r900.toml"
    NURBSD_KR6_CAN_TOML="${PROJECT_SOURCE_DIR}/machines/kr6r900-can.toml"
    NURBSD_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/machines/samples"
    NURBSD_CORPUS_DIR="${NURBSD_CORPUS}"
    NURBSD_VENV_PYTHON="${NURBSD_VENV}/bin/python"
    NURBSD_GEOMDL_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/geomdl_corpus_peer.py")
  gtest_discover_tests(${target} PROPERTIES LABELS ${label})
endfunction()

nurbs_plan_test(nurbs_plan_tests unit NurbsPlanLimitsTest.cpp NurbsPlanActionsTest.cpp NurbsPlanOutputTest.cpp MachineFileTest.cpp
                NurbsPlanMachineCodesTest.cpp)
# A robot's joints through the planner: the KR6's setpoints inside its joint limits, refusals before motion.
nurbs_plan_test(nurbs_plan_joint_tests unit NurbsPlanJointLimitsTest.cpp)
# KRL programs (.src) on the KR6 through nurbs-plan.
nurbs_plan_test(nurbs_plan_krl_tests unit NurbsPlanKrlTest.cpp)
# The LinuxCNC example programs, read in place; geomdl (in the venv) as the independent evaluator.
nurbs_plan_test(nurbs_plan_corpus_tests corpus NurbsPlanCorpusTest.cpp)
# Dense CAM output (rounded 0.01 mm chords) fitted into curves, measured from nurbs-plan's CSV (issue #4).
nurbs_plan_test(nurbs_plan_camfit_tests unit NurbsPlanCamFitTest.cpp)
# The setpoints at every cycle rate: the four places of issue #13 where they broke a limit the plan kept.
nurbs_plan_test(nurbs_plan_cycle_limits_tests unit NurbsPlanCycleLimitsTest.cpp)
# A machine file's kinematics read into the typed models of kinematics/, and its errors.
add_executable(machine_kinematics_tests MachineKinematicsTest.cpp)
target_link_libraries(machine_kinematics_tests PRIVATE nurbsd_machine_file GTest::gtest_main)
target_compile_definitions(machine_kinematics_tests PRIVATE NURBSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(machine_kinematics_tests PROPERTIES LABELS unit)

add_subdirectory(nurbsd)
add_subdirectory(nurbsd-web)

# Property: random programs on the three shipped machines at random cycle rates keep every limit on the
# setpoints (issue #13). A short run here; tools/plan-limits-soak runs the long one.
add_executable(plan_limits_property_tests PlanLimitsPropertyTest.cpp)
target_link_libraries(plan_limits_property_tests PRIVATE nurbsd_setpoint_meter nurbsd_machine_file nurbsd_interp
  nurbsd_planner GTest::gtest_main fmt::fmt)
target_compile_definitions(plan_limits_property_tests PRIVATE NURBSD_MACHINES_DIR="${PROJECT_SOURCE_DIR}/machines")
gtest_discover_tests(plan_limits_property_tests PROPERTIES LABELS unit)
