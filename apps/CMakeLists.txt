add_subdirectory(sphpost)
