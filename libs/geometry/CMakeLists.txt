add_library(scree_geometry
  src/primitives.cpp
  src/part_bodies.cpp
  src/initial_stress.cpp
  src/scene_builder.cpp
  src/wall_gaps.cpp
  src/mesh_tools.cpp
  src/mesh_io.cpp    # assimp
  src/mesh_file_checks.cpp
  src/cad_io.cpp     # gmsh
  src/mesh_check.cpp # CGAL (Polygon Mesh Processing)
  src/mesh_query.cpp # CGAL (AABB tree)
  src/mesh_parts.cpp
  src/symmetry.cpp
)
add_library(scree::geometry ALIAS scree_geometry)
target_include_directories(scree_geometry PUBLIC include)
target_link_libraries(scree_geometry PUBLIC scree::core
                                     PRIVATE scree_warnings CGAL::CGAL assimp::assimp gmsh::gmsh)
# CGAL's headers are not ours: keep their warnings out of -Werror (include them as system).
get_target_property(cgal_includes CGAL::CGAL INTERFACE_INCLUDE_DIRECTORIES)
if(cgal_includes)
  target_include_directories(scree_geometry SYSTEM PRIVATE ${cgal_includes})
endif()
