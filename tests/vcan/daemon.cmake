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
# Not yet part of the suite: under qemu TCG on a loaded host its job faulted with the fail-safe's
# "planner missed its deadline: no progress for 49.5 ms (deadline 40.0 ms)" just after the M6 resume
# (6235 overruns in 22213 cycles); the same job passes in-process (machine_codes_job_tests).
# Run it with -DNURBSD_VCAN_MACHINE_CODES=ON and `ctest -R vcan.daemon_machine_codes`.
option(NURBSD_VCAN_MACHINE_CODES "register the machine codes' VM test (tests/vcan/daemon/mcodes_end_to_end.py)" OFF)
if(NURBSD_VCAN_MACHINE_CODES AND TARGET nurbsd AND TARGET nurbs-drive-sim)
  nurbsd_add_vcan_test(NAME vcan.daemon_machine_codes
    COMMAND ${NURBSD_VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/daemon/mcodes_end_to_end.py
      --nurbsd $<TARGET_FILE:nurbsd> --drive-sim $<TARGET_FILE:nurbs-drive-sim>
      --client-dir ${PROJECT_SOURCE_DIR}/tests/integration
    TIMEOUT 400)
endif()
