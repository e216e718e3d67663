# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (option SCREE_FUZZ, off by default; needs clang: CC=clang CXX=clang++).
# Every Scree target is built with coverage instrumentation and address + undefined-behaviour
# sanitizers (no recovery), so a crash, leak or UB anywhere in our code stops the fuzzer with
# the input. scripts/fuzz configures build-fuzz, builds these and runs each for a bounded
# time on its seed corpus (corpus/<target>/).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SCREE_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()
set(scree_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                     -fno-omit-frame-pointer -g -Wno-unknown-warning-option)
target_compile_options(scree_warnings INTERFACE ${scree_fuzz_flags})
target_link_options(scree_warnings INTERFACE -fsanitize=address,undefined)

# scree_fuzz_target(NAME <libraries>...): NAME_fuzz.cpp -> bin/fuzz_NAME
function(scree_fuzz_target name)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} scree_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

scree_fuzz_target(case_file scree::core)
scree_fuzz_target(frame_reader scree::io hdf5::hdf5)
# The mesh reader (assimp) where libs/geometry has it.
if(EXISTS ${PROJECT_SOURCE_DIR}/libs/geometry/src/mesh_io.cpp)
  scree_fuzz_target(mesh_reader scree::geometry)
  scree_fuzz_target(scene_builder scree::geometry scree::core)
endif()
