# nurbsd-web: the web pendant. nurbsd_web is everything but main(), so that tests reach it.
find_package(Boost 1.74 REQUIRED)  # Beast and Asio are header-only
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_library(nurbsd_web STATIC DdsBridge.cpp HttpServer.cpp JogHold.cpp PendantApi.cpp RelayedCommand.cpp StatusHub.cpp
  ToolpathPreview.cpp)
target_include_directories(nurbsd_web PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nurbsd_web
  PUBLIC nurbsd_dds nurbsd_daemon nurbsd_machine_file nurbsd_interp nurbsd_planner nurbsd_kinematics
  PRIVATE Boost::boost nlohmann_json::nlohmann_json Threads::Threads fmt::fmt spdlog::spdlog)

add_executable(nurbsd-web main.cpp)
target_link_libraries(nurbsd-web PRIVATE nurbsd_web CLI11::CLI11 fmt::fmt spdlog::spdlog)
# The page is served from the source tree in a build, from share/ once installed.
target_compile_definitions(nurbsd-web PRIVATE NURBSD_WEB_ASSETS="${CMAKE_CURRENT_SOURCE_DIR}/www")
install(TARGETS nurbsd-web RUNTIME DESTINATION bin)
install(DIRECTORY www/ DESTINATION share/nurbsd-web)
