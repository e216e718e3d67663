# SPDX-License-Identifier: Apache-2.0
add_executable(solver_tests
  cell_grid_test.cpp
  guards_test.cpp
  kernels_test.cpp
  materials_test.cpp
  memory_account_test.cpp
  pair_symmetry_test.cpp
  solver_physics_test.cpp
  viscosity_test.cpp
)
target_link_libraries(solver_tests PRIVATE scree::solver scree_warnings GTest::gtest_main)
# One executable, two tiers (STYLE.md lesson 11): the pure-function checks are `unit`; the
# whole-solver runs against closed forms (SolverPhysics.*) are `reference` and take seconds.
gtest_discover_tests(solver_tests TEST_FILTER "-SolverPhysics.*" PROPERTIES LABELS unit)
gtest_discover_tests(solver_tests TEST_FILTER "SolverPhysics.*"
                     PROPERTIES LABELS reference TIMEOUT 300)
