# Included by tests/vcan/CMakeLists.txt: nurbsd end to end on vcan0 (tests/vcan/daemon/end_to_end.py):
# nurbsd's CANopen master and nurbs-drive-sim --record as separate processes, driven by the Cyclone
# DDS Python client of tests/integration; targets against nurbs-plan, operator actions, a fault.
if(TARGET nurbsd AND TARGET nurbs-drive-sim AND TARGET nurbs-plan)
  nurbsd_add_vcan_test(NAME vcan.daemon_end_to_end
    COMMAND ${NURBSD_VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/daemon/end_to_end.py
      --nurbsd $<TARGET_FILE:nurbsd> --drive-sim $<TARGET_FILE:nurbs-drive-sim> --nurbs-plan $<TARGET_FILE:nurbs-plan>
      --client-dir ${PROJECT_SOURCE_DIR}/tests/integration
    TIMEOUT 400)
endif()

# The machine codes end to end: tool change and program stop standing until resume, the spindle drive
# (profile velocity) up to speed before the first cut, coolant on the CiA 401 node, an abort stopping the
# spindle (tests/vcan/daemon/mcodes_end_to_end.py).
if(TARGET nurbsd AND TARGET nurbs-drive-sim)
  nurbsd_add_vcan_test(NAME vcan.daemon_machine_codes
    COMMAND ${NURBSD_VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/daemon/mcodes_end_to_end.py
      --nurbsd $<TARGET_FILE:nurbsd> --drive-sim $<TARGET_FILE:nurbs-drive-sim>
      --client-dir ${PROJECT_SOURCE_DIR}/tests/integration
    TIMEOUT 400)
endif()
