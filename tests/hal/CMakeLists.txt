add_executable(hal_tests
  BusLoadTest.cpp
  CanControllerRestartTest.cpp
  CanErrorFrameTest.cpp
  CanOpenMasterTest.cpp
  Cia402StateTest.cpp
  DriveConfiguratorTest.cpp
  DriveMappingTest.cpp
  FaultLatchTest.cpp
  HeartbeatEmcyTest.cpp
  HeartbeatProducerTest.cpp
  NmtMasterTest.cpp
  RealtimeLoopTest.cpp
  SdoClientTest.cpp
)
target_link_libraries(hal_tests PRIVATE nurbsd_hal GTest::gtest_main)
nurbsd_unit_tests(hal_tests)

# Replaces the global operator new to count allocations on the real-time path: its own binary.
add_executable(hal_allocation_tests NoAllocationTest.cpp)
target_link_libraries(hal_allocation_tests PRIVATE nurbsd_hal GTest::gtest_main)
nurbsd_unit_tests(hal_allocation_tests)

# The planning -> real-time hand-over queue, with a real producer and consumer thread.
add_executable(spsc_queue_tests SpscQueueTest.cpp)
target_link_libraries(spsc_queue_tests PRIVATE nurbsd_hal GTest::gtest_main)
nurbsd_unit_tests(spsc_queue_tests)
add_subdirectory(dds)
