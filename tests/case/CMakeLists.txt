# SPDX-License-Identifier: Apache-2.0
# Whole cases through sphprep -> sphrun -> sphpost, each asserting the published figure
# (label `case`). Coarse resolutions keep them inside CI's budget; the seed's resolution is
# scripts/validate (not in CI).
add_test(NAME case.column_collapse_a0.9.coarse
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/column_collapse.sh $<TARGET_FILE_DIR:sphrun>
                 ${PROJECT_SOURCE_DIR}/cases/column_collapse_a0.9/case.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/column_collapse_a0.9 0.01 0.10)
set_tests_properties(case.column_collapse_a0.9.coarse PROPERTIES LABELS case TIMEOUT 1200)
