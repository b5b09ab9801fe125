# Every DDS test runs on the loopback interface, in a domain of its own.
# Cyclone DDS on lo only: lo has no multicast, so discovery goes unicast to localhost.
set(NURBSD_DDS_LOOPBACK
  "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>")

# One folder per area, each owned by the code it tests. Labels: unit, corpus, peer, vcan.
foreach(area planner interp kinematics hal tools integration vcan fuzz bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
