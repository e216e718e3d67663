# SPDX-License-Identifier: Apache-2.0
add_executable(solver_tests
  artificial_stress_test.cpp
  cell_grid_test.cpp
  coulomb_wall_test.cpp
  gradient_correction_test.cpp
  guards_test.cpp
  kernels_test.cpp
  list_skin_test.cpp
  materials_test.cpp
  memory_account_test.cpp
  mirror_test.cpp
  pair_symmetry_test.cpp
  solver_physics_test.cpp
  stress_diffusion_test.cpp
  threads_test.cpp
  viscosity_test.cpp
  sleep_test.cpp
  whole_run_test.cpp
)
# scree::post for the rest criterion (rest.h) that sphpost and the whole-run tests share.
target_link_libraries(solver_tests PRIVATE scree::solver scree::post scree_warnings
                                           GTest::gtest_main)
# One executable, three tiers (STYLE.md lesson 11): the pure-function checks are `unit`; the
# whole-solver runs against closed forms (SolverPhysics.*, WholeRun.*, Threads.*, Sleep.*) are
# `reference` and take seconds; KnownFailure.* (beside them in those files) assert what the
# physics should give where today's solver does not (issue 15): ctest expects each to fail
# (WILL_FAIL, label known_failure) and reports it failed once one passes. Then move that test
# out of KnownFailure and into the suite it belongs to.
gtest_discover_tests(solver_tests
                     TEST_FILTER "-SolverPhysics.*:WholeRun.*:Threads.*:Sleep.*:KnownFailure.*"
                     PROPERTIES LABELS unit)
gtest_discover_tests(solver_tests TEST_FILTER "SolverPhysics.*:WholeRun.*:Threads.*:Sleep.*"
                     PROPERTIES LABELS reference TIMEOUT 300)
gtest_discover_tests(solver_tests TEST_FILTER "KnownFailure.*" TEST_LIST solver_known_failures
                     PROPERTIES WILL_FAIL TRUE TIMEOUT 900)
# Two labels: a list does not survive gtest_discover_tests' PROPERTIES, so they are set by a
# script ctest includes after the discovered tests.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/known_failure_labels.cmake
     "foreach(t IN LISTS solver_known_failures)\n"
     "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"reference;known_failure\")\n"
     "endforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/known_failure_labels.cmake)
