# SPDX-License-Identifier: Apache-2.0
add_executable(post_tests
  generic_test.cpp
  loads_test.cpp
  metrics_test.cpp
  physics_checks_test.cpp
  pipeline_test.cpp
  registry_test.cpp
  slope_metrics_test.cpp
  slope_pipeline_test.cpp
  slope_surface_test.cpp
  symmetry_unfold_test.cpp
)
target_link_libraries(post_tests
  PRIVATE scree::post scree::io scree_warnings nlohmann_json::nlohmann_json GTest::gtest_main)
# The plot script from the source tree, so the chart test needs no install step.
target_compile_definitions(post_tests
  PRIVATE SCREE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/apps/sphpost/plot_column_collapse.py"
          SCREE_SLOPE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/apps/sphpost/plot_slope_flow.py")
gtest_discover_tests(post_tests PROPERTIES LABELS unit)

# The sphpost program on synthetic frames (sphpost_program_test.cpp): runs the built binary.
add_executable(sphpost_program_tests sphpost_program_test.cpp)
target_link_libraries(sphpost_program_tests
  PRIVATE scree::io scree_warnings nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(sphpost_program_tests PRIVATE SCREE_SPHPOST="$<TARGET_FILE:sphpost>")
add_dependencies(sphpost_program_tests sphpost)
gtest_discover_tests(sphpost_program_tests PROPERTIES LABELS unit)
