add_library(scree_solver
  src/cell_grid.cpp
  src/guards.cpp
  src/materials.cpp
  src/neighbour_list.cpp
  src/solver.cpp
  src/solver_guards.cpp
  src/solver_mirror.cpp
  src/solver_sleep.cpp
)
add_library(scree::solver ALIAS scree_solver)
target_include_directories(scree_solver PUBLIC include)
target_link_libraries(scree_solver PUBLIC scree::core OpenMP::OpenMP_CXX PRIVATE scree_warnings)
# The pair loop is the hot path: the compiler may use the build machine's instruction set
# (-march=native: FMA, AVX-512 here), which made sphbench at 100k particles about 1.25 times
# faster (docs/performance.md). Scree is built where it runs (scripts/demo, scripts/test);
# configure with -DSCREE_NATIVE=OFF for a binary that must run on other CPUs.
option(SCREE_NATIVE "Compile the solver for the build machine's CPU (-march=native)" ON)
if(SCREE_NATIVE)
  target_compile_options(scree_solver PRIVATE -march=native)
endif()
# std::sqrt may set errno: without this, every pair's square root is guarded by a compare and
# a branch to the library call for a negative argument, which never comes (r^2 >= 0). Nothing
# in the solver reads errno.
# -ffp-contract=off: the arithmetic is the source's. GCC fuses a * b + c into one rounding
# where its optimiser happens to see the pattern, so a change of code layout that leaves every
# formula alone (a branch turned into a type) moved the answers by an ulp; without fusion
# they follow the written order, and a refactor can be checked bit for bit.
target_compile_options(scree_solver PRIVATE -fno-math-errno -ffp-contract=off)
