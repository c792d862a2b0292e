# `maic report` (report/maic_report.py run by core/cli/report_command.cpp) on results.h5 files
# written by this build's maic: small.yaml (every scale, a few seconds) plus the coating
# outputs added by coating_results.py, and two workflows of workflows/. See test_report.py.
# The tests run Debian's Python, which has python3-matplotlib and python3-h5py (scripts/setup.sh);
# a python3 earlier on PATH (pyenv, a venv) usually lacks them.
find_program(MAIC_REPORT_TEST_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT MAIC_REPORT_TEST_PYTHON)
  find_program(MAIC_REPORT_TEST_PYTHON python3)
endif()
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(driver ${MAIC_REPORT_TEST_PYTHON} -B ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py
    --maic $<TARGET_FILE:maic> --source ${PROJECT_SOURCE_DIR} --work ${work})
set(env OMP_WAIT_POLICY=PASSIVE)

add_test(NAME report.results COMMAND ${driver} results)
set_tests_properties(report.results PROPERTIES FIXTURES_SETUP report_results LABELS report
                     ENVIRONMENT ${env} TIMEOUT 120)
foreach(step page errors render)
  add_test(NAME report.${step} COMMAND ${driver} ${step})
  set_tests_properties(report.${step} PROPERTIES FIXTURES_REQUIRED report_results
                       LABELS report ENVIRONMENT ${env} TIMEOUT 180)
endforeach()
add_test(NAME report.any_workflow COMMAND ${driver} any_workflow)
# after report.results: that step empties the work folder any_workflow writes into (run side by
# side, it deleted any_workflow's output now and then)
set_tests_properties(report.any_workflow PROPERTIES FIXTURES_REQUIRED report_results
                     LABELS report ENVIRONMENT ${env} TIMEOUT 180)
# Installs the whole build into a scratch prefix, like install.out_of_tree: runs alone.
add_test(NAME report.installed COMMAND ${driver} --build ${PROJECT_BINARY_DIR} installed)
set_tests_properties(report.installed PROPERTIES FIXTURES_REQUIRED report_results
                     LABELS "report;install" RUN_SERIAL TRUE ENVIRONMENT ${env} TIMEOUT 180)
