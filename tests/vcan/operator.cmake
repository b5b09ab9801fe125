# Included by tests/vcan/CMakeLists.txt: the operator's verbs on vcan0 (tests/vcan/daemon/operator.py):
# dead-man jog, soft limit, MDI, run from a line, e-stop, against nurbs-drive-sim with candump.
# Not yet part of the suite: it has not come through under qemu TCG on a loaded host (drives missed
# their heartbeats or the start-up timeout); issue #17 stays open until it does.
# Run it with -DNURBSD_VCAN_OPERATOR=ON and `ctest -R vcan.daemon_operator`.
option(NURBSD_VCAN_OPERATOR "register the operator verbs' VM test (tests/vcan/daemon/operator.py)" OFF)
if(NURBSD_VCAN_OPERATOR AND TARGET nurbsd AND TARGET nurbsctl AND TARGET nurbs-drive-sim)
  nurbsd_add_vcan_test(NAME vcan.daemon_operator
    COMMAND ${NURBSD_VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/daemon/operator.py
      --nurbsd $<TARGET_FILE:nurbsd> --nurbsctl $<TARGET_FILE:nurbsctl> --drive-sim $<TARGET_FILE:nurbs-drive-sim>
      --client-dir ${PROJECT_SOURCE_DIR}/tests/integration
    TIMEOUT 400)
endif()
