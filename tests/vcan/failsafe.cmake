# Included by tests/vcan/CMakeLists.txt: fail-safe behaviour on vcan0 (tests/vcan/failsafe/failsafe.py):
# nurbsd killed (-9) or stopped (SIGSTOP) mid-job and the drives stopping by themselves on their
# heartbeat consumer, drive faults injected into nurbs-drive-sim, planner failures through the test
# hook, a restart after a crash that enables nothing; all in one VM boot.
if(TARGET nurbsd AND TARGET nurbs-drive-sim)
  nurbsd_add_vcan_test(NAME vcan.failsafe
    COMMAND ${NURBSD_VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/failsafe/failsafe.py
      --nurbsd $<TARGET_FILE:nurbsd> --drive-sim $<TARGET_FILE:nurbs-drive-sim>
      --client-dir ${PROJECT_SOURCE_DIR}/tests/integration
    TIMEOUT 900)
endif()
