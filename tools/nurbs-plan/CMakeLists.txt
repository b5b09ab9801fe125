add_executable(nurbs-plan main.cpp SetpointCsv.cpp ChordErrorMeter.cpp OperatorSchedule.cpp ProgressBar.cpp)
target_link_libraries(nurbs-plan PRIVATE nurbsd_machine_file nurbsd_interp nurbsd_planner nurbsd_kinematics CLI11::CLI11 fmt::fmt)
target_compile_definitions(nurbs-plan PRIVATE NURBSD_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/tools/plot-path.py")
