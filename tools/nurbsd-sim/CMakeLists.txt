# nurbsd-sim: the daemon with `--bus sim`, one simulated CiA 402 drive (tools/nurbs-drive-sim) per
# [[drives]] node on an in-process bus: for trials and tests without a CAN interface. A separate
# executable so that the shipped nurbsd links no drive simulator (why: README.md, "Simulated drives").
add_library(nurbsd_simulated_drives STATIC SimulatedBus.cpp SimulatedDrives.cpp)
target_include_directories(nurbsd_simulated_drives PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nurbsd_simulated_drives PUBLIC nurbsd_motion nurbsd_drive_sim PRIVATE fmt::fmt)

add_executable(nurbsd-sim main.cpp)
target_link_libraries(nurbsd-sim PRIVATE nurbsd_simulated_drives)
