add_executable(test_kinematics
  DampedLeastSquaresIkTest.cpp
  GantryXyzTest.cpp
  JointLimitCheckTest.cpp
  JointMotionEstimatorTest.cpp
  JointRatesTest.cpp
  OpwKinematicsTest.cpp
  SerialChainTest.cpp
)
target_link_libraries(test_kinematics PRIVATE nurbsd_kinematics nurbsd_machine_file GTest::gtest_main)
target_compile_definitions(test_kinematics PRIVATE NURBSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nurbsd_unit_tests(test_kinematics)

# Peer: Orocos KDL with kdl_parser, reading the same URDF files.
if(NURBSD_PEER_TESTS)
  find_package(orocos_kdl REQUIRED)
  # kdl_parser's config pulls in ament_cmake, whose configure step runs Python with ament_package:
  # Debian's interpreter has it, a pyenv or venv python first on PATH does not.
  if(NOT TARGET Python3::Interpreter AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(kdl_parser REQUIRED)
  add_library(nurbsd_kdl_peer INTERFACE)
  target_include_directories(nurbsd_kdl_peer INTERFACE ${orocos_kdl_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS})
  target_link_libraries(nurbsd_kdl_peer INTERFACE ${orocos_kdl_LIBRARIES} ${kdl_parser_LIBRARIES})

  add_executable(test_kinematics_kdl KdlPeerTest.cpp)
  target_link_libraries(test_kinematics_kdl PRIVATE nurbsd_kinematics nurbsd_kdl_peer GTest::gtest_main)
  target_compile_definitions(test_kinematics_kdl PRIVATE NURBSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_kinematics_kdl PROPERTIES LABELS peer)
endif()

# Benchmarks live in tests/bench/ (bench_kinematics*.cpp); the target is defined here so the
# kinematics area keeps its build in one place. It needs KDL for the comparison.
if(NURBSD_BENCHMARKS AND NURBSD_PEER_TESTS)
  add_executable(bench_kinematics ${PROJECT_SOURCE_DIR}/tests/bench/KinematicsBench.cpp)
  target_link_libraries(bench_kinematics PRIVATE nurbsd_kinematics nurbsd_kdl_peer benchmark::benchmark)
  target_compile_definitions(bench_kinematics PRIVATE NURBSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# KUKA Status/Turn onto the OPW branches.
target_sources(test_kinematics PRIVATE KukaStatusTurnTest.cpp)
