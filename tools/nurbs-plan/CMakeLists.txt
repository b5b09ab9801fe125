# What the setpoints do, measured (limits by finite differences, chord error): nurbs-plan's check of
# its own plans, and the limits property test's.
add_library(nurbsd_setpoint_meter STATIC SetpointLimitMeter.cpp ChordErrorMeter.cpp)
target_include_directories(nurbsd_setpoint_meter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nurbsd_setpoint_meter PUBLIC nurbsd_planner nurbsd_kinematics PRIVATE fmt::fmt)

add_executable(nurbs-plan main.cpp SetpointCsv.cpp OperatorSchedule.cpp ProgressBar.cpp)
target_link_libraries(nurbs-plan PRIVATE nurbsd_setpoint_meter nurbsd_machine_file nurbsd_interp nurbsd_planner nurbsd_kinematics CLI11::CLI11 fmt::fmt)
target_compile_definitions(nurbs-plan PRIVATE NURBSD_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/tools/plot-path.py")
