add_executable(interp_tests
  ArcTest.cpp
  CannedCycleTest.cpp
  ControlFlowTest.cpp
  CutterCompTest.cpp
  GcodeInterpreterTest.cpp
  LineLexerTest.cpp
  NurbsBlocksTest.cpp
  OffsetsTest.cpp
  ParameterFileTest.cpp
  ToolTableFileTest.cpp
  ProgramErrorTest.cpp
  StreamingTest.cpp
  SubroutineFileTest.cpp
  ProgramPathSourceTest.cpp
  MachineCodeCheckTest.cpp
)
target_link_libraries(interp_tests PRIVATE nurbsd_interp GTest::gtest_main)
nurbsd_unit_tests(interp_tests)

# A long loop in bounded memory: a bound that holds only without ASan, so on the Release build too.
add_executable(interp_memory_tests LongLoopMemoryTest.cpp)
target_link_libraries(interp_memory_tests PRIVATE nurbsd_interp GTest::gtest_main)
nurbsd_unit_tests(interp_memory_tests RELEASE_TOO)

# Real programs written elsewhere; read in place, never copied into the project.
set(NURBSD_CORPUS "${PROJECT_SOURCE_DIR}/../shared/corpus" CACHE PATH "Folder of real G-code programs for the corpus tests")
add_executable(interp_corpus_tests CorpusTest.cpp)
target_link_libraries(interp_corpus_tests PRIVATE nurbsd_interp GTest::gtest_main)
target_compile_definitions(interp_corpus_tests PRIVATE NURBSD_CORPUS_DIR="${NURBSD_CORPUS}")
gtest_discover_tests(interp_corpus_tests PROPERTIES LABELS corpus)

# LinuxCNC's interpreter test suite (corpus/linuxcnc-interp), its expected canonical calls as the peer.
add_executable(interp_linuxcnc_tests LinuxCncSuiteTest.cpp CanonTrace.cpp)
target_link_libraries(interp_linuxcnc_tests PRIVATE nurbsd_interp GTest::gtest_main)
target_compile_definitions(interp_linuxcnc_tests PRIVATE NURBSD_CORPUS_DIR="${NURBSD_CORPUS}")
gtest_discover_tests(interp_linuxcnc_tests PROPERTIES LABELS "corpus;peer")

# LinuxCNC's rs274 (Debian linuxcnc-uspace, from tools/install-deps.sh) on random programs.
find_program(NURBSD_RS274 rs274 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT NURBSD_RS274)
  set(NURBSD_RS274 /usr/bin/rs274)
endif()
add_executable(interp_rs274_tests Rs274DifferentialTest.cpp CanonTrace.cpp)
target_link_libraries(interp_rs274_tests PRIVATE nurbsd_interp GTest::gtest_main)
target_compile_definitions(interp_rs274_tests PRIVATE NURBSD_RS274="${NURBSD_RS274}")
gtest_discover_tests(interp_rs274_tests PROPERTIES LABELS peer)

# KUKA KRL subset.
target_sources(interp_tests PRIVATE KrlInterpreterTest.cpp KrlNurbsMatchesGcodeTest.cpp RobotPathTest.cpp)

# A KRL program planned on the KR6 (interp over planner and kinematics).
add_executable(interp_robot_tests KrlOnKr6Test.cpp KrlTrajectoryTest.cpp KrlFirstLineTest.cpp)
target_link_libraries(interp_robot_tests PRIVATE nurbsd_interp nurbsd_kinematics nurbsd_machine_file GTest::gtest_main)
target_compile_definitions(interp_robot_tests PRIVATE NURBSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nurbsd_unit_tests(interp_robot_tests)
