# SPDX-License-Identifier: Apache-2.0
# Whole cases through sphprep -> sphrun -> sphpost. Which runs are tests is listed here; what
# each run sets and asserts (quantity, value, tolerance, source, basis) is in the case's
# cases/CASE/reference.yaml, read by one checker (case_test.py).
#
# scree_case_test(CASE RUN LABEL <label> TIMEOUT <s> [KNOWN_FAILURES]) adds
#   LABEL.CASE.RUN.run             the pipeline (a fixture: run once for the checks below);
#   LABEL.CASE.RUN                 every check not marked known_failure must pass;
#   LABEL.CASE.RUN.known_failures  (with KNOWN_FAILURES; labels LABEL and known_failure)
#                                  passes while each check marked known_failure still fails,
#                                  and fails once one passes: then drop its known_failure line.
set(case_test ${CMAKE_CURRENT_SOURCE_DIR}/case_test.py)
function(scree_case_test case run)
  cmake_parse_arguments(T "KNOWN_FAILURES" "LABEL;TIMEOUT" "" ${ARGN})
  set(name ${T_LABEL}.${case}.${run})
  set(where --case ${PROJECT_SOURCE_DIR}/cases/${case} --run ${run}
            --work ${CMAKE_CURRENT_BINARY_DIR}/${case}_${run})
  add_test(NAME ${name}.run
           COMMAND /usr/bin/python3 ${case_test} run --bin $<TARGET_FILE_DIR:sphrun> ${where})
  set_tests_properties(${name}.run PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
                                              FIXTURES_SETUP ${name})
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${case_test} check ${where})
  set_tests_properties(${name} PROPERTIES LABELS ${T_LABEL} TIMEOUT 60 FIXTURES_REQUIRED ${name})
  if(T_KNOWN_FAILURES)
    add_test(NAME ${name}.known_failures
             COMMAND /usr/bin/python3 ${case_test} check ${where} --known-failures)
    set_tests_properties(${name}.known_failures PROPERTIES LABELS "${T_LABEL};known_failure"
                                                           TIMEOUT 60 FIXTURES_REQUIRED ${name})
  endif()
endfunction()

# CI (label case): coarse resolutions inside CI's budget.
scree_case_test(column_collapse_a0.9 coarse LABEL case TIMEOUT 1200 KNOWN_FAILURES)
scree_case_test(stake_rows_case2 ci LABEL case TIMEOUT 600 KNOWN_FAILURES)
scree_case_test(bar_collapse_bui2008 ci LABEL case TIMEOUT 900)
scree_case_test(sand_bank holds_28 LABEL case TIMEOUT 600)
scree_case_test(sand_bank fails_34 LABEL case TIMEOUT 600)
scree_case_test(stake_rows_case2 coarse LABEL validation TIMEOUT 3600 KNOWN_FAILURES)

# Long validations (label validation: tens of minutes on 2 cores; not part of scripts/test or
# CI): `ctest --test-dir build -L validation`.
scree_case_test(column_collapse_a0.9 seed_resolution LABEL validation TIMEOUT 7200)
scree_case_test(column_collapse_a2.75 coarse LABEL validation TIMEOUT 3600 KNOWN_FAILURES)
scree_case_test(infinite_slope_20 coarse LABEL validation TIMEOUT 1800)

# Every case README's "How to run" block runs as written (issue 14): readme_commands.sh runs
# the commands after the README's `<!-- readme-test: ... -->` marker at the coarse dp and short
# end time the marker names (through --set), and checks each exits 0 and sphpost's report.json
# holds the figures the marker lists. About 10 s each, 26 s for a stake case (to t = 1 s, the
# sand at the stakes), 2 min 10 s for the eight on this machine.
file(GLOB case_readmes RELATIVE ${PROJECT_SOURCE_DIR}/cases ${PROJECT_SOURCE_DIR}/cases/*/README.md)
foreach(readme IN LISTS case_readmes)
  get_filename_component(case_name ${readme} DIRECTORY)
  add_test(NAME case.readme.${case_name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE_DIR:sphrun> ${CMAKE_CURRENT_BINARY_DIR}/readme/${case_name}
                   ${PROJECT_SOURCE_DIR}/cases/${readme})
  set_tests_properties(case.readme.${case_name} PROPERTIES LABELS case TIMEOUT 600)
endforeach()
