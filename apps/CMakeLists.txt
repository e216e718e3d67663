add_subdirectory(sphprep)
add_subdirectory(sphrun)
add_subdirectory(sphpost)
add_subdirectory(sphbench)
