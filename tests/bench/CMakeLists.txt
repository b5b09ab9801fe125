# Google Benchmark targets, one bench_<what> per file. Timing goals live here, not in tests.
# Run them all with tools/bench; one alone: build/release/tests/bench/bench_<what>
if(NURBSD_BENCHMARKS)
  add_executable(bench_planner PlannerBench.cpp)
  target_link_libraries(bench_planner PRIVATE nurbsd_planner benchmark::benchmark_main)
  add_executable(bench_corner_blend CornerBlendBench.cpp)
  target_link_libraries(bench_corner_blend PRIVATE nurbsd_planner benchmark::benchmark_main)
  add_executable(bench_lookahead LookaheadBench.cpp)
  target_link_libraries(bench_lookahead PRIVATE nurbsd_planner benchmark::benchmark)
  add_executable(bench_interp InterpreterBench.cpp)
  target_link_libraries(bench_interp PRIVATE nurbsd_interp benchmark::benchmark)
  add_executable(bench_krl KrlBench.cpp)
  target_link_libraries(bench_krl PRIVATE nurbsd_interp benchmark::benchmark)
  # Program path planning throughput and peak memory (nurbs-plan's pipeline)
  add_executable(bench_trajectory TrajectoryBench.cpp)
  target_link_libraries(bench_trajectory PRIVATE nurbsd_interp nurbsd_planner benchmark::benchmark)
  # What the joints' limits cost the planner per move (KR6).
  add_executable(bench_joint_speed_limit JointSpeedLimitBench.cpp)
  target_link_libraries(bench_joint_speed_limit PRIVATE nurbsd_planner nurbsd_kinematics nurbsd_machine_file benchmark::benchmark)
  target_compile_definitions(bench_joint_speed_limit PRIVATE NURBSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Fitting runs of short lines (dense CAM output) into curves, points per second
  add_executable(bench_line_run_fit LineRunFitBench.cpp)
  target_link_libraries(bench_line_run_fit PRIVATE nurbsd_planner benchmark::benchmark)
  add_executable(bench_realtime_loop RealtimeLoopBench.cpp)
  target_link_libraries(bench_realtime_loop PRIVATE nurbsd_hal benchmark::benchmark)

  # Peer comparisons for tools/bench. The S-curve set is also written out for Ruckig (Python).
  add_executable(bench_scurve SCurveBench.cpp)
  target_link_libraries(bench_scurve PRIVATE nurbsd_planner benchmark::benchmark)
  add_executable(bench_cycle CycleBench.cpp)
  target_link_libraries(bench_cycle PRIVATE nurbsd_planner nurbsd_kinematics nurbsd_hal nurbsd_machine_file benchmark::benchmark)
  target_compile_definitions(bench_cycle PRIVATE NURBSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NURBSD_PEER_TESTS)
    find_package(OpenCASCADE REQUIRED CONFIG)
    add_executable(bench_opencascade OpenCascadeBench.cpp)
    target_include_directories(bench_opencascade SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
    target_link_libraries(bench_opencascade PRIVATE nurbsd_planner TKernel TKMath TKG3d TKGeomBase benchmark::benchmark)
  endif()
endif()

# Command round trip over DDS on loopback (nurbsd_dds against an in-process responder).
if(NURBSD_BENCHMARKS)
  add_executable(bench_dds_round_trip DdsRoundTripBench.cpp)
  target_link_libraries(bench_dds_round_trip PRIVATE nurbsd_dds benchmark::benchmark)
  target_compile_definitions(bench_dds_round_trip PRIVATE NURBSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# `benchmarks` builds every bench_* target of the project, wherever its area defines it (tools/bench).
# tests/bench is the last directory added, so every other area's targets exist here.
if(NURBSD_BENCHMARKS)
  nurbsd_collect_targets(${PROJECT_SOURCE_DIR} "^bench_" all_benchmarks)
  add_custom_target(benchmarks)
  add_dependencies(benchmarks ${all_benchmarks})
endif()
