add_subdirectory(dds)

add_library(nurbsd_hal
  AuxiliaryConfigurator.cpp
  BusConfig.cpp
  BusLoad.cpp
  CanBusSpec.cpp
  CanControllerRestart.cpp
  CanErrorFrame.cpp
  CanOpenMaster.cpp
  Cia402Homing.cpp
  Cia402Master.cpp
  Cia402State.cpp
  Cia402StateMachine.cpp
  CspPdo.cpp
  DriveConfigurator.cpp
  DriveFault.cpp
  DriveMapping.cpp
  DriveStartup.cpp
  EmcyConsumer.cpp
  FaultLatch.cpp
  HeartbeatConsumer.cpp
  HeartbeatProducer.cpp
  LatencyHistogram.cpp
  LoopSdoBus.cpp
  LoopbackCanBus.cpp
  NmtMaster.cpp
  RealtimeLoop.cpp
  SdoAbort.cpp
  SdoClient.cpp
  SocketCanBus.cpp
  SpindleDrive.cpp
  SyncProducer.cpp
)
target_include_directories(nurbsd_hal PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nurbsd_hal PUBLIC Threads::Threads fmt::fmt spdlog::spdlog tomlplusplus::tomlplusplus)
