add_library(scree_core
  src/config.cpp
  src/config_overrides.cpp
  src/error.cpp
  src/log.cpp
  src/mirror_images.cpp
  src/models.cpp
  src/particle_set.cpp
  src/run_parameters.cpp
  src/units.cpp
)
add_library(scree::core ALIAS scree_core)
target_include_directories(scree_core PUBLIC include)
target_link_libraries(scree_core
  PUBLIC Eigen3::Eigen
  PRIVATE scree_warnings yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json)
