add_executable(sphprep main.cpp mesh_case.cpp)
target_link_libraries(sphprep PRIVATE scree::core scree::geometry scree::io CLI11::CLI11
                                      nlohmann_json::nlohmann_json scree_warnings)
