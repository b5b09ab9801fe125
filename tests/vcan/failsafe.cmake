# Included by tests/vcan/CMakeLists.txt: fail-safe behaviour on vcan0 (tests/vcan/failsafe/failsafe.py):
# nurbsd killed (-9) or stopped (SIGSTOP) mid-job and the drives stopping by themselves on their
# heartbeat consumer, drive faults injected into nurbs-drive-sim, planner failures through the test
# hook, a restart after a crash that enables nothing; all in one VM boot.
# Not yet part of the suite: under qemu TCG on a loaded 2-core host it has not come through once (its
# strict "consumer time + 1 cycle" checks against an emulated CPU); issue #15 stays open until it does.
# Run it with -DNURBSD_VCAN_FAILSAFE=ON and `ctest -R vcan.failsafe`.
option(NURBSD_VCAN_FAILSAFE "register the fail-safe VM test (tests/vcan/failsafe)" OFF)
if(NURBSD_VCAN_FAILSAFE AND TARGET nurbsd AND TARGET nurbs-drive-sim)
  nurbsd_add_vcan_test(NAME vcan.failsafe
    COMMAND ${NURBSD_VENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/failsafe/failsafe.py
      --nurbsd $<TARGET_FILE:nurbsd> --drive-sim $<TARGET_FILE:nurbs-drive-sim>
      --client-dir ${PROJECT_SOURCE_DIR}/tests/integration
    TIMEOUT 900)
endif()
