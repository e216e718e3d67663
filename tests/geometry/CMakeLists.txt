# SPDX-License-Identifier: Apache-2.0
# Geometry from meshes and CAD: fills against closed-form volumes, CAD against STL, wall gap
# checks, bad geometry (label unit: each test runs in about a second or less).
add_executable(geometry_tests
  mesh_fill_test.cpp
  fill_packing_test.cpp
  mesh_wall_test.cpp
  mesh_bad_input_test.cpp
  mesh_fuzz_regressions_test.cpp
  part_bodies_test.cpp
  particle_budget_test.cpp
  geo_parameters_test.cpp
  symmetry_test.cpp
  initial_stress_test.cpp
)
target_link_libraries(geometry_tests PRIVATE scree::geometry scree::core scree::solver scree_warnings
                                             GTest::gmock GTest::gtest_main)
target_compile_definitions(geometry_tests
                           PRIVATE SCREE_GEOMETRY_TEST_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/inputs"
                                   SCREE_GEOMETRY_DIR="${PROJECT_SOURCE_DIR}/geometry")
gtest_discover_tests(geometry_tests PROPERTIES LABELS unit)

# Sand dropped onto mesh walls through the solver (label case: a few seconds of CPU).
add_executable(geometry_drop_tests drop_test.cpp)
target_link_libraries(geometry_drop_tests PRIVATE scree::geometry scree::solver scree::core
                                                  scree_warnings GTest::gtest_main)
gtest_discover_tests(geometry_drop_tests PROPERTIES LABELS case)
