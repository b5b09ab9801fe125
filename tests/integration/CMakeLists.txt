# Tests that run a real-time loop run alone (RUN_SERIAL): since the fail-safe, a starved setpoint queue
# or a late TPDO is a fault, and a test beside them on a 2-core machine starves them.
# The daemon as processes: nurbsd-scripted (the daemon frame over a scripted stand-in for motion),
# nurbsd and nurbsctl, driven by an independent Python client, and tools/run-job as users run it.
# The daemon's in-process unit tests are in tests/tools/nurbsd, the DDS wrapper's in tests/hal/dds.
# Every DDS test runs on the loopback interface, in a domain of its own (see dds_domain below),
# under a discovery tag of its process (so runs from other checkouts on this host stay apart).

add_library(nurbsd_scripted_executor STATIC ScriptedJobExecutor.cpp)
target_link_libraries(nurbsd_scripted_executor PUBLIC nurbsd_daemon)

add_executable(nurbsd-scripted ScriptedNurbsdMain.cpp)
target_link_libraries(nurbsd-scripted PRIVATE nurbsd_scripted_executor)

# Process tests: an independent client on the Cyclone DDS Python binding against the daemon.
set(python ${NURBSD_VENV}/bin/python)
set(dds_domain 60)
foreach(case commands two_daemons status_rate shutdown nurbsctl krl operator homing parameters)
  add_test(NAME daemon_${case}
    COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/test_daemon_${case}.py
      --daemon $<TARGET_FILE:nurbsd-scripted> --nurbsctl $<TARGET_FILE:nurbsctl> --nurbsd $<TARGET_FILE:nurbsd>
      --nurbsd-sim $<TARGET_FILE:nurbsd-sim> --domain ${dds_domain})
  # NURBSD_INSECURE: these cases test the daemon's commands, states and shutdown and the operator's
  # verbs (operator), not DDS Security; daemon_security (below) runs its daemons secured, as shipped.
  set_tests_properties(daemon_${case} PROPERTIES LABELS integration TIMEOUT 120 RUN_SERIAL TRUE
    ENVIRONMENT "CYCLONEDDS_URI=${NURBSD_DDS_LOOPBACK};PYTHONDONTWRITEBYTECODE=1;NURBSD_INSECURE=1")
  math(EXPR dds_domain "${dds_domain} + 1")
endforeach()
# Two daemon restarts and nine jobs on the real-time simulator: 70 s on the 2-core development VM.
set_tests_properties(daemon_parameters PROPERTIES TIMEOUT 240)

# DDS Security end to end: a cell of its own, the daemons secured as shipped, independent clients.
add_test(NAME daemon_security
  COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/test_daemon_security.py
    --daemon $<TARGET_FILE:nurbsd-scripted> --nurbsctl $<TARGET_FILE:nurbsctl> --nurbsd $<TARGET_FILE:nurbsd>
    --nurbsd-sim $<TARGET_FILE:nurbsd-sim> --domain ${dds_domain})
set_tests_properties(daemon_security PROPERTIES LABELS integration TIMEOUT 300
  ENVIRONMENT "CYCLONEDDS_URI=${NURBSD_DDS_LOOPBACK};PYTHONDONTWRITEBYTECODE=1")
math(EXPR dds_domain "${dds_domain} + 1")

add_test(NAME nurbsd_service_unit COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/test_nurbsd_service.py)
set_tests_properties(nurbsd_service_unit PROPERTIES LABELS unit ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# tools/run-job (what the main job runs once the motion pipeline is wired), on the stand-in.
add_test(NAME run_job_script
  COMMAND ${PROJECT_SOURCE_DIR}/tools/run-job ${PROJECT_SOURCE_DIR}/machines/gantry-xyz.toml
    ${CMAKE_CURRENT_SOURCE_DIR}/jobs/square.ngc)
set_tests_properties(run_job_script PROPERTIES LABELS integration TIMEOUT 60
  ENVIRONMENT "NURBSD_DAEMON=$<TARGET_FILE:nurbsd-scripted>;NURBSD_CTL=$<TARGET_FILE:nurbsctl>;NURBSD_SCRIPTED_LINE_MS=20"
  PASS_REGULAR_EXPRESSION "gantry-xyz square.ngc: done after [0-9.]+ s, 100.0 % of the path, last line 4")

# A sample program through nurbsd-sim --bus sim and nurbsctl run, as README gives the main job.
function(run_job_test name machine program expected)
  add_test(NAME ${name} COMMAND ${PROJECT_SOURCE_DIR}/tools/run-job ${PROJECT_SOURCE_DIR}/machines/${machine}.toml
    ${PROJECT_SOURCE_DIR}/machines/samples/${program})
  set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT 90 RUN_SERIAL TRUE
    ENVIRONMENT "NURBSD_DAEMON=$<TARGET_FILE:nurbsd-sim>;NURBSD_CTL=$<TARGET_FILE:nurbsctl>"
    PASS_REGULAR_EXPRESSION "${machine} ${program}: done after [0-9.]+ s, 100.0 % of the path, ${expected}.*nurbsd real-time loop: [0-9]+ cycles, [0-9]+ overruns, [0-9]+ starved")
endfunction()
run_job_test(run_job_simulated_drives gantry-xyz sample-mix.ngc "last line 21")
# A CAM-style job: tool change and G43, G28/G53 retracts, G81/G83 holes, G41 contour passes in an O-word loop, a subroutine.
run_job_test(run_job_cam_sample gantry-xyz cam-drill-contour.ngc "last line 52")
# A KRL job (.src: PTP, LIN, CIRC, WAIT, SPLINE) on the KR6 driven over CAN.
run_job_test(run_job_krl_kr6 kr6r900-can kr6-sample.src "last line 23")

# README.md's first screen pastes the main job's output: the same lines (numbers masked), in order.
add_test(NAME readme_main_job_output
  COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/test_readme_main_job.py ${PROJECT_SOURCE_DIR})
set_tests_properties(readme_main_job_output PROPERTIES LABELS integration TIMEOUT 120 RUN_SERIAL TRUE
  ENVIRONMENT "NURBSD_DAEMON=$<TARGET_FILE:nurbsd-sim>;NURBSD_CTL=$<TARGET_FILE:nurbsctl>;PYTHONDONTWRITEBYTECODE=1")

# tools/main-job takes run-job's order (machine, program); the old order and one argument are
# refused before anything is installed or built, so these cost nothing.
add_test(NAME main_job_old_argument_order
  COMMAND ${PROJECT_SOURCE_DIR}/tools/main-job ${PROJECT_SOURCE_DIR}/machines/samples/sample-mix.ngc
    ${PROJECT_SOURCE_DIR}/machines/gantry-xyz.toml)
set_tests_properties(main_job_old_argument_order PROPERTIES LABELS integration TIMEOUT 10
  PASS_REGULAR_EXPRESSION "main-job: the machine file comes first: tools/main-job [^ ]*gantry-xyz.toml [^ ]*sample-mix.ngc")
add_test(NAME main_job_one_argument
  COMMAND ${PROJECT_SOURCE_DIR}/tools/main-job ${PROJECT_SOURCE_DIR}/machines/gantry-xyz.toml)
set_tests_properties(main_job_one_argument PROPERTIES LABELS integration TIMEOUT 10
  PASS_REGULAR_EXPRESSION "usage: tools/main-job \\[MACHINE_FILE PROGRAM_FILE\\]")


# nurbsd-web in Debian's headless Chromium, driven by Selenium, against the shipped nurbsd on
# simulated drives (nurbsd-sim); screenshots of the running job land in web-pendant/ of this build folder.
# NURBSD_INSECURE: it tests the page and its relay to the daemon, not DDS Security (daemon_security does).
add_test(NAME web_pendant_browser
  COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/test_web_pendant.py
    --nurbsd $<TARGET_FILE:nurbsd-sim> --web $<TARGET_FILE:nurbsd-web> --source ${PROJECT_SOURCE_DIR}
    --artifacts ${CMAKE_CURRENT_BINARY_DIR}/web-pendant --domain 90)
set_tests_properties(web_pendant_browser PROPERTIES LABELS "integration;browser" TIMEOUT 400 RUN_SERIAL TRUE
  ENVIRONMENT "CYCLONEDDS_URI=${NURBSD_DDS_LOOPBACK};PYTHONDONTWRITEBYTECODE=1;NURBSD_INSECURE=1")
