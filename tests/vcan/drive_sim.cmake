# Included by tests/vcan/CMakeLists.txt (branch vm): the drive simulator against python canopen
# (PyPI) as an independent master on vcan0: SDO through the shipped EDS, BaseNode402 to Operation
# enabled, CSP motion over SYNC/RPDO/TPDO, an injected fault and its EMCY.
if(TARGET nurbs-drive-sim)
  nurbsd_add_vcan_test(NAME vcan.drive_sim_canopen_peer
    COMMAND ${NURBSD_VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/drive_sim_canopen_peer.py
            $<TARGET_FILE:nurbs-drive-sim> ${PROJECT_SOURCE_DIR}/machines/nurbsd-drive.eds
    TIMEOUT 300)
endif()

# The simulator's spindle (profile velocity mode) and CiA 401 I/O node against python canopen as the
# master: mode, ramp and target reached read back over SDO, the outputs written over SDO and RPDO1.
if(TARGET nurbs-drive-sim)
  nurbsd_add_vcan_test(NAME vcan.spindle_io_canopen_peer
    COMMAND ${NURBSD_VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/spindle_io_canopen_peer.py
            $<TARGET_FILE:nurbs-drive-sim> ${PROJECT_SOURCE_DIR}/machines/nurbsd-drive.eds
            ${PROJECT_SOURCE_DIR}/machines/nurbsd-io.eds
    TIMEOUT 240)
endif()
