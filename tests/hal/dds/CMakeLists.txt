# The DDS wrapper and its sample checks. Each test case uses a DDS domain of its own (written in the test), so cases run in parallel.
add_executable(test_dds_channel DdsChannelTest.cpp SampleCheckTest.cpp CommandAdmissionTest.cpp)
target_link_libraries(test_dds_channel PRIVATE nurbsd_dds GTest::gtest_main)
# The generated C types, to send samples the wrapper would refuse to send.
target_include_directories(test_dds_channel PRIVATE $<TARGET_PROPERTY:nurbsd_dds_types,INTERFACE_INCLUDE_DIRECTORIES>)
add_dependencies(test_dds_channel nurbsd_dds_types_generate)
nurbsd_unit_tests(test_dds_channel PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=${NURBSD_DDS_LOOPBACK}")
