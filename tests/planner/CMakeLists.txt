add_executable(planner_tests
  LineTest.cpp
  CircularArcTest.cpp
  NurbsTest.cpp
  CurveFrameTest.cpp
  ArcLengthTableTest.cpp
  CentripetalLimitTest.cpp
  ChordErrorLimitTest.cpp
  TrapezoidalProfileTest.cpp
  ParameterPredictorTest.cpp
  BlockInterpolatorTest.cpp
  PathPlannerTest.cpp
  PathPlannerActionsTest.cpp
  SCurveProfileTest.cpp
  LookaheadPlannerTest.cpp
  TrajectoryLongProgramTest.cpp
  AxisJerkLimitTest.cpp
)
target_link_libraries(planner_tests PRIVATE nurbsd_planner GTest::gtest_main)
nurbsd_unit_tests(planner_tests)

if(NURBSD_PEER_TESTS)
  # OpenCASCADE's Geom_BSplineCurve is the independent NURBS evaluator.
  find_package(OpenCASCADE REQUIRED CONFIG)
  add_executable(planner_peer_tests NurbsVsOpenCascadeTest.cpp)
  target_include_directories(planner_peer_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(planner_peer_tests PRIVATE nurbsd_planner TKernel TKMath TKG3d GTest::gtest_main)
  gtest_discover_tests(planner_peer_tests PROPERTIES LABELS peer)

  add_executable(scurve_peer_tests SCurveRuckigPeerTest.cpp)
  target_link_libraries(scurve_peer_tests PRIVATE nurbsd_planner GTest::gtest_main)
  target_compile_definitions(scurve_peer_tests PRIVATE
    NURBSD_VENV_PYTHON="${NURBSD_VENV}/bin/python"
    NURBSD_RUCKIG_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/scurve_ruckig_peer.py")
  gtest_discover_tests(scurve_peer_tests PROPERTIES LABELS peer)
endif()

# G64 corner blends, and spliced into the whole trajectory; corners inside one curve.
add_executable(corner_blend_tests TrimmedCurveTest.cpp QuinticBezierTest.cpp SampledMaximumTest.cpp CornerBlendTest.cpp
  PathBlendTest.cpp InnerCornersTest.cpp)
target_link_libraries(corner_blend_tests PRIVATE nurbsd_planner GTest::gtest_main)
nurbsd_unit_tests(corner_blend_tests)

# Tool-frame interpolation modes and the interpolating spline (KRL).
target_sources(planner_tests PRIVATE
  InterpolatingSplineTest.cpp
  RotationalInterpolationTest.cpp
)

# Per-cycle poses of one robot motion mapped to the KR6's joints (planner over kinematics).
add_executable(planner_robot_tests PoseInterpolatorKr6Test.cpp JointSpeedLimitTest.cpp)
target_link_libraries(planner_robot_tests PRIVATE nurbsd_planner nurbsd_kinematics nurbsd_machine_file GTest::gtest_main)
target_compile_definitions(planner_robot_tests PRIVATE NURBSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nurbsd_unit_tests(planner_robot_tests)

# Dense CAM output: runs of short lines fitted with one cubic within a tolerance (issue #4).
target_sources(planner_tests PRIVATE
  SplineFitTest.cpp
  LineRunFitterTest.cpp
)

# Joint moves (KRL PTP), the orientation speed limit in PathPlanner and $CIRC_TYPE #PATH (branch krl).
add_executable(joint_move_tests JointMoveTest.cpp)
target_link_libraries(joint_move_tests PRIVATE nurbsd_planner GTest::gtest_main)
nurbsd_unit_tests(joint_move_tests)
