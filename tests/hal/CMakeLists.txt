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
gtest_discover_tests(hal_tests PROPERTIES LABELS unit)

# Replaces the global operator new to count allocations on the real-time path: its own binary.
add_executable(hal_allocation_tests NoAllocationTest.cpp)
target_link_libraries(hal_allocation_tests PRIVATE nurbsd_hal GTest::gtest_main)
gtest_discover_tests(hal_allocation_tests PROPERTIES LABELS unit)

# The planning -> real-time hand-over queue, with a real producer and consumer thread.
add_executable(spsc_queue_tests SpscQueueTest.cpp)
target_link_libraries(spsc_queue_tests PRIVATE nurbsd_hal GTest::gtest_main)
gtest_discover_tests(spsc_queue_tests PROPERTIES LABELS unit)
add_subdirectory(dds)
