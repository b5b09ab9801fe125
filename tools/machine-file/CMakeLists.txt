# nurbsd_machine_file: reads machines/NAME.toml once and hands each section to its user.
# MachineCodeRunner: the program's spindle, coolant, tool and stop codes as its motion reaches them.
add_library(nurbsd_machine_file MachineFile.cpp MachineIo.cpp MachineCodeRunner.cpp OfflineMachineCodes.cpp)
target_include_directories(nurbsd_machine_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(nurbsd_machine_file
  PUBLIC nurbsd_interp nurbsd_planner nurbsd_kinematics
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
