add_library(scree_geometry
  src/primitives.cpp
  src/scene_builder.cpp
)
add_library(scree::geometry ALIAS scree_geometry)
target_include_directories(scree_geometry PUBLIC include)
target_link_libraries(scree_geometry PUBLIC scree::core PRIVATE scree_warnings)
