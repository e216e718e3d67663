add_executable(sphrun main.cpp load_recorder.cpp run_loop.cpp)
target_link_libraries(sphrun PRIVATE scree::core scree::solver scree::io scree::post CLI11::CLI11 scree_warnings)
target_include_directories(sphrun PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
