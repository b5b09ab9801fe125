# The simulated CiA 402 drive: a library (embedded by nurbsd-sim's `--bus sim`; the shipped nurbsd
# links none of it) and its executable.
add_library(nurbsd_drive_sim
  Cia402StateMachine.cpp
  DriveDictionary.cpp
  DriveRecorder.cpp
  DriveSimulator.cpp
  EdsWriter.cpp
  HeartbeatConsumer.cpp
  HomingProcedure.cpp
  MotorModel.cpp
  NmtSlave.cpp
  NodeSet.cpp
  ObjectDictionary.cpp
  PdoMapping.cpp
  ScheduledFault.cpp
  SdoServer.cpp
  SimulatedDrive.cpp
  SimulatedIoNode.cpp
)
target_include_directories(nurbsd_drive_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nurbsd_drive_sim PUBLIC nurbsd_hal PRIVATE fmt::fmt)

add_executable(nurbs-drive-sim main.cpp)
target_link_libraries(nurbs-drive-sim PRIVATE nurbsd_drive_sim CLI11::CLI11 spdlog::spdlog fmt::fmt)
