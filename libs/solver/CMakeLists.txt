add_library(scree_solver
  src/cell_grid.cpp
  src/guards.cpp
  src/materials.cpp
  src/solver.cpp
  src/solver_guards.cpp
)
add_library(scree::solver ALIAS scree_solver)
target_include_directories(scree_solver PUBLIC include)
target_link_libraries(scree_solver PUBLIC scree::core OpenMP::OpenMP_CXX PRIVATE scree_warnings)
# The pair loop is the hot path: let the compiler use this machine's vector units only when
# asked (SCREE_NATIVE), so binaries stay portable by default.
option(SCREE_NATIVE "Compile the solver for the build machine's CPU (-march=native)" OFF)
if(SCREE_NATIVE)
  target_compile_options(scree_solver PRIVATE -march=native)
endif()
