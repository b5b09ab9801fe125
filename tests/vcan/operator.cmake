# Included by tests/vcan/CMakeLists.txt: the operator's verbs on vcan0 (tests/vcan/daemon/operator.py):
# dead-man jog, soft limit, MDI, run from a line, e-stop, against nurbs-drive-sim with candump.
if(TARGET nurbsd AND TARGET nurbsctl AND TARGET nurbs-drive-sim)
  nurbsd_add_vcan_test(NAME vcan.daemon_operator
    COMMAND ${NURBSD_VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/daemon/operator.py
      --nurbsd $<TARGET_FILE:nurbsd> --nurbsctl $<TARGET_FILE:nurbsctl> --drive-sim $<TARGET_FILE:nurbs-drive-sim>
      --client-dir ${PROJECT_SOURCE_DIR}/tests/integration
    TIMEOUT 400)
endif()
