# nurbsd: the daemon. nurbsd_daemon is everything but main(), so that tests run the same frame
# with a stand-in executor and the motion pipeline plugs into main.cpp.
add_library(nurbsd_daemon STATIC
  BusSpec.cpp
  DaemonMain.cpp
  FeedOverride.cpp
  SpindleOverride.cpp
  JobDaemon.cpp
  JobStateMachine.cpp
  JogCommand.cpp
  JournalLog.cpp
  MachineName.cpp
  MdiSession.cpp
  ProgramPath.cpp
  RunMarker.cpp
)
target_include_directories(nurbsd_daemon PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nurbsd_daemon PUBLIC nurbsd_dds nurbsd_machine_file spdlog::spdlog fmt::fmt PRIVATE CLI11::CLI11)

# The motion pipeline behind a job: planning thread -> SPSC queue -> real-time loop -> CANopen.
add_library(nurbsd_motion STATIC
  DriveBus.cpp
  JobPlanner.cpp
  JogProgram.cpp
  MachineHoming.cpp
  RunFromLine.cpp
  KrlRunFromLine.cpp
  PlannerFaultHook.cpp
  MotionJobExecutor.cpp
  ProgramDryRun.cpp
  SetpointFollower.cpp
)
target_include_directories(nurbsd_motion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nurbsd_motion
  PUBLIC nurbsd_daemon nurbsd_machine_file nurbsd_interp nurbsd_planner nurbsd_kinematics nurbsd_hal
  PRIVATE fmt::fmt spdlog::spdlog)

# The shipped daemon: SocketCAN only, no drive simulator (`--bus sim` is nurbsd-sim's, tools/nurbsd-sim).
add_executable(nurbsd main.cpp)
target_link_libraries(nurbsd PRIVATE nurbsd_motion)
install(TARGETS nurbsd RUNTIME DESTINATION bin)
install(FILES nurbsd.service DESTINATION lib/systemd/system)
