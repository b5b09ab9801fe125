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
nurbsd_unit_tests(drive_sim_tests)

# The master's homing against the simulated drives, the real-time loop running: alone (RUN_SERIAL).
add_executable(homing_tests HomingTest.cpp)
target_link_libraries(homing_tests PRIVATE nurbsd_drive_sim GTest::gtest_main)
nurbsd_unit_tests(homing_tests PROPERTIES RUN_SERIAL TRUE)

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
  if(label STREQUAL unit)
    nurbsd_unit_tests(${target})
  else()
    gtest_discover_tests(${target} PROPERTIES LABELS ${label})
  endif()
endfunction()

nurbs_plan_test(nurbs_plan_tests unit NurbsPlanLimitsTest.cpp NurbsPlanActionsTest.cpp NurbsPlanOutputTest.cpp MachineFileTest.cpp KeptParametersTest.cpp
                NurbsPlanMachineCodesTest.cpp SubroutinePathTest.cpp)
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
# The limits property's failures (tools/plan-limits-soak), cut down, at the cycle rates they failed at.
nurbs_plan_test(nurbs_plan_soak_cases_tests unit NurbsPlanSoakCasesTest.cpp)
# A machine file's kinematics read into the typed models of kinematics/, and its errors.
add_executable(machine_kinematics_tests MachineKinematicsTest.cpp)
target_link_libraries(machine_kinematics_tests PRIVATE nurbsd_machine_file GTest::gtest_main)
target_compile_definitions(machine_kinematics_tests PRIVATE NURBSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nurbsd_unit_tests(machine_kinematics_tests)

add_subdirectory(nurbsd)
add_subdirectory(nurbsd-web)

# Property: random programs on the three shipped machines at random cycle rates keep every limit on the
# setpoints (issue #13). A short run here; tools/plan-limits-soak runs the long one.
add_executable(plan_limits_property_tests PlanLimitsPropertyTest.cpp)
target_link_libraries(plan_limits_property_tests PRIVATE nurbsd_setpoint_meter nurbsd_machine_file nurbsd_interp
  nurbsd_planner GTest::gtest_main fmt::fmt)
target_compile_definitions(plan_limits_property_tests PRIVATE NURBSD_MACHINES_DIR="${PROJECT_SOURCE_DIR}/machines")
nurbsd_unit_tests(plan_limits_property_tests)

if(NURBSD_PEER_TESTS)
  # TOPP-RA (toppra, in the venv) as the time-optimal peer of robot plans (issue #14): nurbsd's duration over
  # TOPP-RA's on the joint path nurbsd commanded, with the same joint limits, path speed and path acceleration
  # (tangential, and normal on curves as nurbsd bounds it); nurbsd's joints by finite differences within their
  # limits on every one. "HighJerk": path jerk 1e9 mm/s^3, so only the lookahead's method separates the two
  # (asserted <= 1.05, but 1.10 on the x_tangent circle, whose joint path kinks where the turn rate steps at the
  # line's join: nurbsd passes it at the junction speed, TOPP-RA's spline through the setpoints rounds it); at
  # the machines' own jerk the bound is what today's single-acceleration lookahead holds. The ratios are printed.
  set(toppra_peer ${NURBSD_VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/toppra_peer.py $<TARGET_FILE:nurbs-plan>)
  set(kr6 ${PROJECT_SOURCE_DIR}/machines/kr6r900.toml)
  # The UR5 ships without planner limits: the KR6's but 1000 mm/s^2.
  set(ur5 ${PROJECT_SOURCE_DIR}/machines/ur5.toml)
  set(ur5_path --with
      "[cycle]\\nhz = 1000\\n[path]\\ntolerance_mm = 0.01\\nmax_feed_mm_s = 250\\nmax_accel_mm_s2 = 1000\\nmax_jerk_mm_s3 = 20000")
  set(toppra_dir ${CMAKE_CURRENT_SOURCE_DIR}/toppra)
  set(high_jerk --max-jerk 1e9)
  function(toppra_peer_test name bound)
    add_test(NAME ToppraPeer.${name} COMMAND ${toppra_peer} ${ARGN} --max-ratio ${bound})
    set_tests_properties(ToppraPeer.${name} PROPERTIES LABELS peer)
  endfunction()
  toppra_peer_test(Kr6SquareTurningLine 1.06 ${kr6} ${toppra_dir}/kr6-square.src --from-line 8)
  toppra_peer_test(Kr6SquareTurningLineHighJerk 1.05 ${kr6} ${toppra_dir}/kr6-square.src --from-line 8 --max-accel 1000 ${high_jerk})
  toppra_peer_test(Kr6XTangentCircle 1.12 ${kr6} ${toppra_dir}/kr6-xtangent-circ.src --from-line 8)
  toppra_peer_test(Kr6XTangentCircleHighJerk 1.10 ${kr6} ${toppra_dir}/kr6-xtangent-circ.src --from-line 8 ${high_jerk})
  toppra_peer_test(Kr6Arc 1.05 ${kr6} ${toppra_dir}/arc.ngc)
  toppra_peer_test(Kr6ArcHighJerk 1.05 ${kr6} ${toppra_dir}/arc.ngc ${high_jerk})
  toppra_peer_test(Kr6Nurbs 1.06 ${kr6} ${toppra_dir}/hook.ngc)
  toppra_peer_test(Kr6NurbsHighJerk 1.05 ${kr6} ${toppra_dir}/hook.ngc ${high_jerk})
  toppra_peer_test(Kr6NearWrist 1.05 ${kr6} ${toppra_dir}/kr6-near-wrist.ngc --from-line 4)
  toppra_peer_test(Kr6NearWristHighJerk 1.05 ${kr6} ${toppra_dir}/kr6-near-wrist.ngc --from-line 4 ${high_jerk})
  toppra_peer_test(Kr6NearJoint1Axis 1.05 ${kr6} ${toppra_dir}/kr6-near-axis1.ngc --from-line 4)
  toppra_peer_test(Kr6NearJoint1AxisHighJerk 1.05 ${kr6} ${toppra_dir}/kr6-near-axis1.ngc --from-line 4 ${high_jerk})
  toppra_peer_test(Ur5Arc 1.10 ${ur5} ${toppra_dir}/arc.ngc ${ur5_path})
  toppra_peer_test(Ur5ArcHighJerk 1.05 ${ur5} ${toppra_dir}/arc.ngc ${ur5_path} ${high_jerk})
  toppra_peer_test(Ur5Nurbs 1.10 ${ur5} ${toppra_dir}/hook.ngc ${ur5_path})
  toppra_peer_test(Ur5NurbsHighJerk 1.05 ${ur5} ${toppra_dir}/hook.ngc ${ur5_path} ${high_jerk})
endif()
