# SPDX-License-Identifier: Apache-2.0
# Whole cases through sphprep -> sphrun -> sphpost, each asserting the published figure
# (label `case`). Coarse resolutions keep them inside CI's budget; the seed's resolution is
# scripts/validate (not in CI).
add_test(NAME case.column_collapse_a0.9.coarse
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/column_collapse.sh $<TARGET_FILE_DIR:sphrun>
                 ${PROJECT_SOURCE_DIR}/cases/column_collapse_a0.9/case.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/column_collapse_a0.9 0.01 0.10)
set_tests_properties(case.column_collapse_a0.9.coarse PROPERTIES LABELS case TIMEOUT 1200)

# The seed's resolution, dp = 5 mm (about 22,600 sand particles): runout within 5 % of the law.
# Label `validation`: long (tens of minutes on 2 cores), not part of scripts/test or CI;
# run it with `ctest --test-dir build -L validation` or scripts/validate.
add_test(NAME validation.column_collapse_a0.9.seed_resolution
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/column_collapse.sh $<TARGET_FILE_DIR:sphrun>
                 ${PROJECT_SOURCE_DIR}/cases/column_collapse_a0.9/case.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/column_collapse_a0.9_dp5mm 0.005 0.05)
set_tests_properties(validation.column_collapse_a0.9.seed_resolution
                     PROPERTIES LABELS validation TIMEOUT 7200)
