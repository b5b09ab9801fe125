# Every DDS test runs on the loopback interface, in a domain of its own.
# Cyclone DDS on lo only: lo has no multicast, so discovery goes unicast to localhost.
set(NURBSD_DDS_LOOPBACK
  "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>")

# The targets of DIR and its subfolders whose names match REGEX.
function(nurbsd_collect_targets dir regex out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  list(FILTER targets INCLUDE REGEX "${regex}")
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    nurbsd_collect_targets(${sub} "${regex}" sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# One folder per area, each owned by the code it tests. Labels: unit, corpus, peer, vcan.
foreach(area planner interp kinematics hal tools integration vcan fuzz bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# `test_programs`: what the ASan flavour builds (tools/build asan), the test programs of these areas and
# what they need, not the tools' executables no unit test starts (CI builds each flavour once).
set(test_programs)
foreach(area planner interp kinematics hal tools fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    nurbsd_collect_targets(${CMAKE_CURRENT_SOURCE_DIR}/${area} "." targets)
    foreach(target ${targets})
      get_target_property(type ${target} TYPE)
      if(type STREQUAL "EXECUTABLE")
        list(APPEND test_programs ${target})
      endif()
    endforeach()
  endif()
endforeach()
add_custom_target(test_programs)
add_dependencies(test_programs ${test_programs})
