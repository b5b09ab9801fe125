# nurbsd_machine_file: a machine file (machines/NAME.toml) parsed once into the typed description
# every tool receives, and the one assembly of the motion pipeline from it (ProgramTrajectory).
# MachineCodeRunner: the program's spindle, coolant, tool and stop codes as its motion reaches them.
add_library(nurbsd_machine_file HomingPlan.cpp KinematicsReader.cpp MachineFile.cpp ProgramTrajectory.cpp SoftLimits.cpp
            MachineIo.cpp MachineCodeRunner.cpp OfflineMachineCodes.cpp KeptParameters.cpp KeptToolTable.cpp)
target_include_directories(nurbsd_machine_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(nurbsd_machine_file
  PUBLIC nurbsd_interp nurbsd_planner nurbsd_kinematics nurbsd_hal tomlplusplus::tomlplusplus
  PRIVATE fmt::fmt)
