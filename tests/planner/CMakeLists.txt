add_executable(planner_tests
  test_line.cpp
  test_circular_arc.cpp
  test_nurbs.cpp
  test_curve_frame.cpp
  test_arc_length_table.cpp
  test_centripetal_limit.cpp
  test_chord_error_limit.cpp
  test_trapezoidal_profile.cpp
  test_parameter_predictor.cpp
  test_block_interpolator.cpp
  test_path_planner.cpp
  test_path_planner_actions.cpp
  scurve_profile_test.cpp
  lookahead_planner_test.cpp
  trajectory_long_program_test.cpp
  test_axis_jerk_limit.cpp
)
target_link_libraries(planner_tests PRIVATE nurbsd_planner GTest::gtest_main)
gtest_discover_tests(planner_tests PROPERTIES LABELS unit)

if(NURBSD_PEER_TESTS)
  # OpenCASCADE's Geom_BSplineCurve is the independent NURBS evaluator.
  find_package(OpenCASCADE REQUIRED CONFIG)
  add_executable(planner_peer_tests test_nurbs_vs_opencascade.cpp)
  target_include_directories(planner_peer_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(planner_peer_tests PRIVATE nurbsd_planner TKernel TKMath TKG3d GTest::gtest_main)
  gtest_discover_tests(planner_peer_tests PROPERTIES LABELS peer)

  add_executable(scurve_peer_tests scurve_ruckig_peer_test.cpp)
  target_link_libraries(scurve_peer_tests PRIVATE nurbsd_planner GTest::gtest_main)
  target_compile_definitions(scurve_peer_tests PRIVATE
    NURBSD_VENV_PYTHON="${NURBSD_VENV}/bin/python"
    NURBSD_RUCKIG_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/scurve_ruckig_peer.py")
  gtest_discover_tests(scurve_peer_tests PROPERTIES LABELS peer)
endif()

# G64 corner blends, and spliced into the whole trajectory.
add_executable(corner_blend_tests test_trimmed_curve.cpp test_quintic_bezier.cpp test_sampled_maximum.cpp test_corner_blend.cpp
  test_path_blend.cpp)
target_link_libraries(corner_blend_tests PRIVATE nurbsd_planner GTest::gtest_main)
gtest_discover_tests(corner_blend_tests PROPERTIES LABELS unit)

# Tool-frame interpolation modes and the interpolating spline (KRL).
target_sources(planner_tests PRIVATE
  test_interpolating_spline.cpp
  test_rotational_interpolation.cpp
)

# Per-cycle poses of one robot motion mapped to the KR6's joints (planner over kinematics).
add_executable(planner_robot_tests test_pose_interpolator_kr6.cpp test_joint_speed_limit.cpp)
target_link_libraries(planner_robot_tests PRIVATE nurbsd_planner nurbsd_kinematics GTest::gtest_main)
target_compile_definitions(planner_robot_tests PRIVATE NURBSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(planner_robot_tests PROPERTIES LABELS unit)

# Dense CAM output: runs of short lines fitted with one cubic within a tolerance (issue #4).
target_sources(planner_tests PRIVATE
  test_spline_fit.cpp
  test_line_run_fitter.cpp
)

# Joint moves (KRL PTP), the orientation speed limit in PathPlanner and $CIRC_TYPE #PATH (branch krl).
add_executable(joint_move_tests test_joint_move.cpp)
target_link_libraries(joint_move_tests PRIVATE nurbsd_planner GTest::gtest_main)
gtest_discover_tests(joint_move_tests PROPERTIES LABELS unit)
