# Included by tests/vcan/CMakeLists.txt: nurbsd end to end on vcan0, its CANopen master against
# nurbs-drive-sim as separate processes, commanded by the Cyclone DDS Python client of tests/integration
# (and nurbsctl).
#
# Targets against nurbs-plan, operator actions, a fault (tests/vcan/daemon/end_to_end.py).
if(TARGET nurbsd AND TARGET nurbs-drive-sim AND TARGET nurbs-plan)
  nurbsd_add_vcan_test(NAME vcan.daemon_end_to_end
    COMMAND ${NURBSD_VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/daemon/end_to_end.py
      --nurbsd $<TARGET_FILE:nurbsd> --drive-sim $<TARGET_FILE:nurbs-drive-sim> --nurbs-plan $<TARGET_FILE:nurbs-plan>
      --client-dir ${PROJECT_SOURCE_DIR}/tests/integration
    TIMEOUT 400)
endif()

# Three scenarios, each a script that reports its own checks, run one after the other in ONE VM boot by
# tests/vcan/scenarios.py (a boot and a Python start cost tens of seconds under TCG); the output frames
# each scenario and ends with a pass/fail line per scenario.
#   machine_codes  tool change and program stop until resume, the spindle up to speed before the first
#                  cut, coolant on the CiA 401 node, an abort stopping the spindle (daemon/mcodes_end_to_end.py)
#   operator       homing on the drives' homing mode, dead-man jog, soft limit, MDI, run from a line,
#                  e-stop, bad arguments (daemon/operator.py)
#   failsafe       kill -9 / SIGSTOP mid-job and the drives stopping on their heartbeat consumer, drive
#                  faults and a planner failure latched, a restart after a crash enabling nothing
#                  (failsafe/failsafe.py)
# One alone: tools/vcan-vm -- build/venv/bin/python tests/vcan/scenarios.py --only NAME ARGS...
if(TARGET nurbsd AND TARGET nurbsctl AND TARGET nurbs-drive-sim)
  nurbsd_add_vcan_test(NAME vcan.daemon_scenarios
    COMMAND ${NURBSD_VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.py
      --nurbsd $<TARGET_FILE:nurbsd> --nurbsctl $<TARGET_FILE:nurbsctl> --drive-sim $<TARGET_FILE:nurbs-drive-sim>
      --client-dir ${PROJECT_SOURCE_DIR}/tests/integration
    TIMEOUT 2400)
endif()
