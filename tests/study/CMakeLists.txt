# SPDX-License-Identifier: Apache-2.0
# Design studies. Unit (label unit): the study file, its expansion and statistics. The
# programs (label study, run by scripts/test in CI; seconds per run): a tiny wedge study run
# here (the reference table), killed with SIGKILL and restarted, run through a real
# single-node Slurm; a run stopped by a guard, recorded while the study goes on; bad studies,
# each an error naming the study line before any run.
add_executable(study_tests study_unit_test.cpp)
target_link_libraries(study_tests PRIVATE scree::study scree::core scree_warnings GTest::gmock
                                          GTest::gtest_main)
gtest_discover_tests(study_tests PROPERTIES LABELS unit)

set(study_bin $<TARGET_FILE_DIR:sphstudy>)
set(study_file ${CMAKE_CURRENT_SOURCE_DIR}/wedge_tiny.yaml)
set(study_work ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME study.local
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_local.sh ${study_bin} ${study_file}
                 ${study_work}/local)
set_tests_properties(study.local PROPERTIES LABELS study TIMEOUT 600
                                            FIXTURES_SETUP study_reference)
add_test(NAME study.kill_restart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_kill_restart.sh ${study_bin} ${study_file}
                 ${study_work}/killed ${study_work}/local)
set_tests_properties(study.kill_restart PROPERTIES LABELS study TIMEOUT 600
                                                   FIXTURES_REQUIRED study_reference)
add_test(NAME study.slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_slurm.sh ${study_bin} ${study_file}
                 ${study_work}/slurm ${study_work}/local)
set_tests_properties(study.slurm PROPERTIES LABELS study TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
                                            FIXTURES_REQUIRED study_reference)
add_test(NAME study.bad_studies
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_bad.sh ${study_bin}
                 ${CMAKE_CURRENT_SOURCE_DIR} ${study_work}/bad)
set_tests_properties(study.bad_studies PROPERTIES LABELS study TIMEOUT 300)
add_test(NAME study.failed_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_failed_run.sh ${study_bin}
                 ${CMAKE_CURRENT_SOURCE_DIR} ${study_work}/failed)
set_tests_properties(study.failed_run PROPERTIES LABELS study TIMEOUT 300)

# scripts/speed_chart (issue 18's chart) on a made-up study whose Pareto fronts and fastest
# runs within 5 and 10 % are known (speed_chart_test.py says which).
add_test(NAME study.speed_chart
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/speed_chart_test.py
                 ${PROJECT_SOURCE_DIR}/scripts/speed_chart ${study_work}/speed_chart)
set_tests_properties(study.speed_chart PROPERTIES LABELS unit TIMEOUT 120)

# scripts/stability_map (issue 18's map) on a made-up study whose classes are known.
add_test(NAME study.stability_map
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stability_map_test.py
                 ${PROJECT_SOURCE_DIR}/scripts/stability_map ${study_work}/stability_map)
set_tests_properties(study.stability_map PROPERTIES LABELS unit TIMEOUT 120)

# The command line (label unit): --help, a missing study, a subcommand left out, a run that is
# not in the study, a study file that is not there.
set(check ${PROJECT_SOURCE_DIR}/tests/apps/check.sh)
set(sphstudy $<TARGET_FILE:sphstudy>)
function(study_cli_test name code)
  add_test(NAME study.cli.${name} COMMAND bash ${check} --code ${code} ${ARGN})
  set_tests_properties(study.cli.${name} PROPERTIES LABELS unit TIMEOUT 60)
endfunction()
study_cli_test(help 0 --stdout-match "sphstudy submit STUDY" -- ${sphstudy} --help)
study_cli_test(no_subcommand 1 --match "A subcommand is required" -- ${sphstudy})
study_cli_test(no_study 1 --match "STUDY is required" -- ${sphstudy} run)
study_cli_test(no_such_study 2 --match "nostudy\\.yaml: cannot open the study file"
               -- ${sphstudy} list ${CMAKE_CURRENT_BINARY_DIR}/nostudy.yaml)
study_cli_test(no_such_run 2 --match "no run '99' in this study \\(runs 0 to 3"
               -- ${sphstudy} run-one ${study_file} -o ${study_work}/cli --run 99)
