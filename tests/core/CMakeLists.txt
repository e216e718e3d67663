# SPDX-License-Identifier: Apache-2.0
add_executable(core_tests
  config_test.cpp
  fuzz_regressions_test.cpp
  overrides_test.cpp
  mirror_images_test.cpp
  particle_set_test.cpp
  run_parameters_test.cpp
  units_test.cpp
)
target_link_libraries(core_tests PRIVATE scree::core scree_warnings GTest::gmock GTest::gtest_main)
# DISCOVERY_TIMEOUT: listing the tests of the sanitizer build on a loaded machine takes >5 s.
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
