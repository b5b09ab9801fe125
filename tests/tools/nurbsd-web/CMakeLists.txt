# Unit tests of nurbsd-web's pieces that need no socket and no daemon: what it relays, and the held jog's lease.
add_executable(nurbsd_web_tests JogHoldTest.cpp RelayedCommandTest.cpp)
target_link_libraries(nurbsd_web_tests PRIVATE nurbsd_web GTest::gtest_main)
nurbsd_unit_tests(nurbsd_web_tests TEST_PREFIX "nurbsd_web.")
