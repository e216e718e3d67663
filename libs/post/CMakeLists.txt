# SPDX-License-Identifier: Apache-2.0
# Metrics computed from the solver's frames (column collapse: runout, front, profiles, the
# reference laws; slope flows: front, height map, regions, obstacles) and
# the report that holds them. Reads only what the solver wrote: depends on core and io.
add_library(scree_post
  src/charts.cpp
  src/column.cpp
  src/column_collapse.cpp
  src/frames.cpp
  src/generic.cpp
  src/front.cpp
  src/height_map.cpp
  src/lube2004.cpp
  src/metric_registry.cpp
  src/obstacle.cpp
  src/obstacle_loads.cpp
  src/physics_checks.cpp
  src/profile.cpp
  src/rest.cpp
  src/report.cpp
  src/report_json.cpp
  src/report_page.cpp
  src/sand.cpp
  src/scene_kind.cpp
  src/slope_flow.cpp
  src/slope_surface.cpp
  src/slope_report.cpp
  src/slope_setup.cpp
  src/symmetry_unfold.cpp
)
add_library(scree::post ALIAS scree_post)
target_include_directories(scree_post PUBLIC include)
target_link_libraries(scree_post
  PUBLIC scree::core scree::io
  PRIVATE scree_warnings nlohmann_json::nlohmann_json)
