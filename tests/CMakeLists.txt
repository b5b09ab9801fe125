# Every DDS test runs on the loopback interface, in a domain of its own.
# Cyclone DDS on lo only: lo has no multicast, so discovery goes unicast to localhost.
set(NURBSD_DDS_LOOPBACK
  "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>")

# The targets of DIR and its subfolders whose names match REGEX.
function(nurbsd_collect_targets dir regex out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  list(FILTER targets INCLUDE REGEX "${regex}")
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    nurbsd_collect_targets(${sub} "${regex}" sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# One precompiled header for every unit-test program: GoogleTest, Eigen and fmt are most of what a test
# file parses. The test programs only: the product's files compile without it, so a header of the
# product that misses an include still fails to build. Off under ccache by default: ccache caches no
# compile that uses a precompiled header (unless told to be sloppy), and a cache hit is cheaper still.
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(test_pch_default OFF)
else()
  set(test_pch_default ON)
endif()
option(NURBSD_TEST_PCH "Unit-test programs share one precompiled header" ${test_pch_default})
if(NURBSD_TEST_PCH)
  add_library(nurbsd_test_pch STATIC TestPch.cpp)
  target_link_libraries(nurbsd_test_pch PUBLIC GTest::gtest Eigen3::Eigen fmt::fmt)
  target_precompile_headers(nurbsd_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <fmt/format.h>)
endif()

# A unit-test program: TARGET's tests discovered with the label unit (the other arguments go to
# gtest_discover_tests). tools/test-all runs the unit tests once, under ASan+UBSan; the Release suite
# (target suite_programs below) does not build these programs. A program with tests of another label
# is no unit-test program: give those tests a program of their own.
#   RELEASE_TOO  label unit-release instead: the tests run under ASan+UBSan and on the Release build, which
#                builds TARGET then; for tests with assertions that hold only without the sanitizers.
function(nurbsd_unit_tests target)
  cmake_parse_arguments(PARSE_ARGV 1 unit "RELEASE_TOO" "" "")
  set(label unit)
  if(unit_RELEASE_TOO)
    set(label unit-release)
  else()
    set_property(GLOBAL APPEND PROPERTY NURBSD_UNIT_TEST_PROGRAMS ${target})
  endif()
  set(args ${unit_UNPARSED_ARGUMENTS})
  list(FIND args PROPERTIES at)
  if(at EQUAL -1)
    list(APPEND args PROPERTIES LABELS ${label})
  else()
    math(EXPR at "${at} + 1")
    list(INSERT args ${at} LABELS ${label})
  endif()
  gtest_discover_tests(${target} ${args})
  if(NURBSD_TEST_PCH)
    target_precompile_headers(${target} REUSE_FROM nurbsd_test_pch)
    # Where the compiler cannot use the header as built (gcc, for a program whose flags differ), it reads
    # the header's text, which needs the include paths of what it includes.
    target_link_libraries(${target} PRIVATE Eigen3::Eigen fmt::fmt)
  endif()
  # Where the program is not built (the Release suite), gtest's stand-in test TARGET_NOT_BUILT is a unit
  # test too: -L unit still fails on it, -LE unit leaves it out.
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${target}_not_built_label.cmake CONTENT
    "if(NOT EXISTS \"$<TARGET_FILE:${target}>\")\n  set_tests_properties(${target}_NOT_BUILT PROPERTIES LABELS unit)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${target}_not_built_label.cmake)
endfunction()

# One folder per area, each owned by the code it tests. Labels: unit, corpus, peer, integration, browser,
# vcan, and unit-release (unit tests that run on the Release build as well: nurbsd_unit_tests RELEASE_TOO).
foreach(area planner interp kinematics hal tools integration vcan fuzz bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# `test_programs`: what the ASan flavour builds (tools/build asan), the test programs of these areas and
# what they need, not the tools' executables no unit test starts (CI builds each flavour once).
set(test_programs)
foreach(area planner interp kinematics hal tools fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    nurbsd_collect_targets(${CMAKE_CURRENT_SOURCE_DIR}/${area} "." targets)
    foreach(target ${targets})
      get_target_property(type ${target} TYPE)
      if(type STREQUAL "EXECUTABLE")
        list(APPEND test_programs ${target})
      endif()
    endforeach()
  endif()
endforeach()
add_custom_target(test_programs)
add_dependencies(test_programs ${test_programs})

# `suite_programs`: what the Release suite of tools/test-all builds (tools/build release suite_programs):
# every tool, every test program but the unit-test ones (their tests run under ASan+UBSan), and the
# libraries loaded at run time. Not the benchmarks: CI runs none of them, tools/bench builds its own.
nurbsd_collect_targets(${PROJECT_SOURCE_DIR} "." all_targets)
get_property(unit_test_programs GLOBAL PROPERTY NURBSD_UNIT_TEST_PROGRAMS)
set(benchmark_programs)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  nurbsd_collect_targets(${CMAKE_CURRENT_SOURCE_DIR}/bench "." benchmark_programs)
endif()
set(suite_programs)
foreach(target ${all_targets})
  get_target_property(type ${target} TYPE)
  if(type MATCHES "^(EXECUTABLE|SHARED_LIBRARY|MODULE_LIBRARY)$" AND NOT target MATCHES "^(bench|fuzz)_"
     AND NOT target IN_LIST unit_test_programs AND NOT target IN_LIST benchmark_programs)
    list(APPEND suite_programs ${target})
  endif()
endforeach()
add_custom_target(suite_programs)
add_dependencies(suite_programs ${suite_programs})
