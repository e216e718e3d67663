add_executable(sphbench main.cpp machine_info.cpp)
target_link_libraries(sphbench PRIVATE scree::core scree::geometry scree::solver CLI11::CLI11
                                       nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
                                       scree_warnings)
# For `git describe` at run time and the default case file.
target_compile_definitions(sphbench PRIVATE SCREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            SCREE_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                                            SCREE_NATIVE_BUILD=$<BOOL:${SCREE_NATIVE}>)

# The geometry figures of issue 3 (inside tests/s, closest points/s, 1e6 fill particles).
add_executable(bench_geometry geometry_bench.cpp)
target_link_libraries(bench_geometry PRIVATE scree::geometry scree_warnings)
target_include_directories(sphbench PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
