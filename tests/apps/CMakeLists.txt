# SPDX-License-Identifier: Apache-2.0
# The programs on bad inputs: each test runs a built program through check.sh, which checks
# the exit status and that stderr names the file or key and says what to change. Tiny
# scenes (dp = 20 mm, 0.02 s) keep them fast.
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check.sh)
set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(fixtures ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
set(case_file ${PROJECT_SOURCE_DIR}/cases/column_collapse_a0.9/case.yaml)
set(sphprep $<TARGET_FILE:sphprep>)
set(sphrun $<TARGET_FILE:sphrun>)
set(sphpost $<TARGET_FILE:sphpost>)
set(coarse --set dp=0.02 --set time.end=0.02 --set time.output_interval=0.01)

# scree_app_test(NAME CODE <exit status> [MATCH <ERE>...] [STDOUT_MATCH <ERE>...] [FIXTURE]
#                COMMAND <program> <args>...)
function(scree_app_test name)
  cmake_parse_arguments(T "FIXTURE" "CODE" "MATCH;STDOUT_MATCH;COMMAND" ${ARGN})
  set(args)
  foreach(m IN LISTS T_MATCH)
    list(APPEND args --match "${m}")
  endforeach()
  foreach(m IN LISTS T_STDOUT_MATCH)
    list(APPEND args --stdout-match "${m}")
  endforeach()
  add_test(NAME apps.${name} COMMAND bash ${check} --code ${T_CODE} ${args} -- ${T_COMMAND})
  set_tests_properties(apps.${name} PROPERTIES LABELS unit TIMEOUT 120)
  if(T_FIXTURE)
    set_tests_properties(apps.${name} PROPERTIES FIXTURES_REQUIRED scree_app_fixtures)
  endif()
endfunction()

# A tiny valid scene and frames, a scene of another format version, a truncated frame.
add_test(NAME apps.fixtures
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_fixtures.sh $<TARGET_FILE_DIR:sphrun>
                 ${case_file} ${fixtures})
set_tests_properties(apps.fixtures PROPERTIES LABELS unit TIMEOUT 120
                                              FIXTURES_SETUP scree_app_fixtures)

# --help, and a bad command line (exit status 1 as --help says).
foreach(program sphprep sphrun sphpost)
  scree_app_test(${program}.help CODE 0 COMMAND ${${program}} --help)
endforeach()
scree_app_test(sphprep.bad_option CODE 1 MATCH "not expected: --no-such-option"
               COMMAND ${sphprep} ${inputs}/tiny.yaml --no-such-option)
scree_app_test(sphprep.no_case CODE 1 MATCH "case is required" COMMAND ${sphprep})
scree_app_test(sphrun.bad_option CODE 1 MATCH "not expected: --no-such-option"
               COMMAND ${sphrun} --no-such-option)
scree_app_test(sphpost.bad_option CODE 1 MATCH "not expected: --no-such-option"
               COMMAND ${sphpost} --no-such-option)

# sphbench's sweep with repeats (issue 6): the thread counts run back to back in each repeat,
# and the speed-up and the figures are medians over the repeats.
scree_app_test(sphbench.sweep_repeat CODE 0
               STDOUT_MATCH "speed-up 1 -> 2 threads at [0-9]+ particles: [0-9.]+ \\(median of 2 repeats"
                            "median of 2 at [0-9]+ particles, 2 threads: [0-9.e+]+ particle-steps/s"
               COMMAND $<TARGET_FILE:sphbench> --sweep --sizes 2000 --repeat 2 --warmup 2
                       --steps 2 -q)

# sphprep: the case file.
scree_app_test(sphprep.valid_tiny_case CODE 0
               COMMAND ${sphprep} ${inputs}/tiny.yaml -o ${work}/tiny -q)
scree_app_test(sphprep.empty_yaml CODE 2
               MATCH "empty\\.yaml: the case file is empty" "see cases/\\*/case\\.yaml"
               COMMAND ${sphprep} ${inputs}/empty.yaml -o ${work}/empty)
scree_app_test(sphprep.malformed_yaml CODE 2
               MATCH "bad_indent\\.yaml:6: malformed YAML" "check the indentation"
               COMMAND ${sphprep} ${inputs}/bad_indent.yaml -o ${work}/bad_indent)
scree_app_test(sphprep.negative_density CODE 2
               MATCH "case\\.yaml \\(--set material\\.rho=-1\\): key 'material\\.rho'"
                     "out of range: it must be greater than 0 kg/m\\^3"
               COMMAND ${sphprep} ${case_file} ${coarse} --set material.rho=-1 -o ${work}/rho)
scree_app_test(sphprep.phi_95_deg CODE 2
               MATCH "key 'material\\.phi': value 95 deg is out of range"
                     "between 0 deg and 89 deg"
               COMMAND ${sphprep} ${case_file} ${coarse} "--set" "material.phi=95 deg"
                       -o ${work}/phi)
scree_app_test(sphprep.end_before_start CODE 2
               MATCH "key 'time\\.end': the end time 0\\.5 s must come after the start time 1 s"
                     "raise time\\.end or lower time\\.start"
               COMMAND ${sphprep} ${case_file} ${coarse} --set time.start=1 --set time.end=0.5
                       -o ${work}/time)
scree_app_test(sphprep.unknown_key CODE 2
               MATCH "key 'material\\.colour': unknown key" "remove it"
               COMMAND ${sphprep} ${case_file} ${coarse} --set material.colour=red
                       -o ${work}/unknown)
scree_app_test(sphprep.unknown_key_in_file CODE 2
               MATCH "unknown_key\\.yaml:8: key 'material\\.colour': unknown key" "remove it"
               COMMAND ${sphprep} ${inputs}/unknown_key.yaml -o ${work}/unknown_file)
scree_app_test(sphprep.missing_required_key CODE 2
               MATCH "missing_E\\.yaml:[0-9]+: key 'material\\.E': required value is missing"
                     "e\\.g\\. 'E: 1 Pa'"
               COMMAND ${sphprep} ${inputs}/missing_E.yaml -o ${work}/missing)
scree_app_test(sphprep.misspelt_key CODE 2
               MATCH "key 'material\\.rho': required value is missing"
                     "this section has 'rhoo' \\(line 6\\): is it misspelt 'rho'\\?"
               COMMAND ${sphprep} ${inputs}/misspelt_rho.yaml -o ${work}/misspelt)
scree_app_test(sphprep.missing_unit CODE 2
               MATCH "no_unit\\.yaml:7: key 'material\\.E': '5e6' needs a unit of"
                     "e\\.g\\. '5e6 Pa'"
               COMMAND ${sphprep} ${inputs}/no_unit.yaml -o ${work}/no_unit)
# A bare number from --set is SI (angles in degrees), even in a units: explicit case.
scree_app_test(sphprep.set_bare_number_is_si CODE 0
               COMMAND ${sphprep} ${case_file} ${coarse} --set material.phi=32 -o ${work}/bare -q)
scree_app_test(sphprep.wrong_unit CODE 2
               MATCH "key 'material\\.E': '5 m' has unit of m but"
               COMMAND ${sphprep} ${case_file} ${coarse} "--set" "material.E=5 m" -o ${work}/unit)
scree_app_test(sphprep.non_scalar_key CODE 2
               MATCH "list_key\\.yaml:4: a key must be a plain name"
               COMMAND ${sphprep} ${inputs}/list_key.yaml -o ${work}/list_key)
scree_app_test(sphprep.set_inside_a_value CODE 2
               MATCH "key 'material\\.rho\\.x': --set cannot go inside 'material\\.rho'"
               COMMAND ${sphprep} ${case_file} ${coarse} --set material.rho.x=1 -o ${work}/inside)
scree_app_test(sphprep.set_without_value CODE 2
               MATCH "--set expects KEY=VALUE"
               COMMAND ${sphprep} ${case_file} ${coarse} --set dp -o ${work}/noval)
# A list entry addressed by its name: (walls.stakes = the wall named stakes), and a name no
# entry has, which names the --set and the names there are (issue 14).
set(stake_case ${PROJECT_SOURCE_DIR}/cases/stake_rows_case1/case.yaml)
scree_app_test(sphprep.set_wall_by_name CODE 0
               STDOUT_MATCH "stakes: .*stakes_case2\\.stl: 1188 triangles"
               COMMAND ${sphprep} ${stake_case} --set dp=0.02
                       --set walls.stakes.file=../../geometry/stake_rows/stakes_case2.stl
                       -o ${work}/wall_by_name)
scree_app_test(sphprep.set_wall_by_unknown_name CODE 2
               MATCH "case\\.yaml: key 'walls\\.stake\\.file': --set: no entry of the list 'walls' is named 'stake'"
                     "named panels, side_walls, stakes, catch_floor"
               COMMAND ${sphprep} ${stake_case} --set walls.stake.file=x.stl
                       -o ${work}/wall_by_bad_name)
scree_app_test(sphprep.zero_gravity_lithostatic CODE 2
               MATCH "key 'gravity': is zero, but stiffness model 'lithostatic'" "model: elastic"
               COMMAND ${sphprep} ${case_file} ${coarse} "--set" "gravity=0 0 0"
                       --set stiffness.model=lithostatic -o ${work}/gravity)
# stiffness.model mach: E lowered so the P-wave speed is speed / 0.1.
scree_app_test(sphprep.stiffness_mach CODE 0
               STDOUT_MATCH "stiffness \\(mach\\)" "waves: P 35 m/s"
               COMMAND ${sphprep} ${case_file} ${coarse} --set stiffness.model=mach
                       "--set" "stiffness.speed=3.5 m/s" -o ${work}/mach)
scree_app_test(sphprep.stiffness_mach_needs_speed CODE 2
               MATCH "key 'stiffness': model 'mach' takes the flow's top speed" "give 'stiffness\\.speed'"
               COMMAND ${sphprep} ${case_file} ${coarse} "--set" "gravity=0 0 0"
                       -o ${work}/mach_nospeed)
# The old pressure: section is named and renamed.
scree_app_test(sphprep.pressure_section_renamed CODE 2
               MATCH "key 'pressure': the pressure: section is now stiffness:"
               COMMAND ${sphprep} ${case_file} ${coarse} --set pressure.model=mach
                       -o ${work}/pressure_old)
# A folder where a mesh file belongs names the mesh files in it; an optional key misspelt
# gets the same suggestion as a required one (issue 14).
scree_app_test(sphprep.mesh_file_is_a_folder CODE 2
               MATCH "mesh_is_a_folder\\.yaml:15: key 'fills\\.0\\.file': .*inputs: is a folder, not a mesh file"
                     "e\\.g\\. .*inputs/chute\\.stl \\(it holds chute\\.stl, empty\\.stl\\)"
               COMMAND ${sphprep} ${inputs}/mesh_is_a_folder.yaml -o ${work}/mesh_folder)
scree_app_test(sphprep.misspelt_optional_key CODE 2
               MATCH "misspelt_cohesion\\.yaml:10: key 'material\\.cohesoin': unknown key"
                     "is it misspelt 'cohesion'\\?"
               COMMAND ${sphprep} ${inputs}/misspelt_cohesion.yaml -o ${work}/misspelt_cohesion)
scree_app_test(sphprep.case_is_a_folder CODE 2
               MATCH "is a folder, not a case file"
               COMMAND ${sphprep} ${inputs} -o ${work}/folder)
scree_app_test(sphprep.no_such_case CODE 2
               MATCH "no_such\\.yaml: cannot open the case file"
               COMMAND ${sphprep} ${inputs}/no_such.yaml -o ${work}/nosuch)

# sphrun: the scene file.
scree_app_test(sphrun.other_format_version CODE 2 FIXTURE
               MATCH "other_version/scene\\.h5: file format version 99, but this Scree reads version 1"
                     "re-run sphprep"
               COMMAND ${sphrun} ${fixtures}/other_version/scene.h5 -o ${work}/other_version -q)
scree_app_test(sphrun.frame_instead_of_scene CODE 2 FIXTURE
               MATCH "frame_00001\\.h5: this is a frame file, not a scene file"
               COMMAND ${sphrun} ${fixtures}/frames/frame_00001.h5 -o ${work}/frame_scene -q)
# A case or a mesh where the scene belongs: run sphprep first (issue 14).
scree_app_test(sphrun.case_file_instead_of_scene CODE 2
               MATCH "tiny\\.yaml: not an HDF5 file: it looks like a case file, not a scene file"
                     "run sphprep on it first \\(sphprep .*tiny\\.yaml -o DIR\\), then sphrun DIR/scene\\.h5"
               COMMAND ${sphrun} ${inputs}/tiny.yaml -o ${work}/not_hdf5 -q)
scree_app_test(sphrun.mesh_file_instead_of_scene CODE 2
               MATCH "chute\\.stl: not an HDF5 file: it looks like a mesh file" "run sphprep on it first"
               COMMAND ${sphrun} ${inputs}/chute.stl -o ${work}/not_hdf5_mesh -q)
scree_app_test(sphrun.threads_negative CODE 1 MATCH "--threads: Value -3 not in range 1 to"
               COMMAND ${sphrun} ${inputs}/tiny.yaml --threads -3)
scree_app_test(sphrun.threads_zero CODE 1 MATCH "--threads: Value 0 not in range 1 to"
               COMMAND ${sphrun} ${inputs}/tiny.yaml --threads 0)
scree_app_test(sphrun.no_such_scene CODE 3
               MATCH "no_such\\.h5: no such file; check the path"
               COMMAND ${sphrun} ${work}/no_such.h5 -o ${work}/no_scene -q)
scree_app_test(sphrun.resume_without_checkpoint CODE 3 FIXTURE
               MATCH "checkpoint\\.h5: no checkpoint to resume from \\(run without --resume\\)"
               COMMAND ${sphrun} ${fixtures}/scene/scene.h5 -o ${work}/no_checkpoint --resume -q)

# sphpost: the frames folder.
scree_app_test(sphpost.truncated_frame CODE 2 FIXTURE
               MATCH "truncated_frames/frame_00001\\.h5: not an HDF5 file or truncated"
                     "re-create it"
               COMMAND ${sphpost} ${fixtures}/truncated_frames -o ${work}/truncated --no-plots)
scree_app_test(sphpost.no_frames CODE 2 FIXTURE
               MATCH "scene: the folder holds no frame files" "run sphrun first"
               COMMAND ${sphpost} ${fixtures}/scene -o ${work}/no_frames --no-plots)
scree_app_test(sphpost.scene_instead_of_frames CODE 2 FIXTURE
               MATCH "scene/scene\\.h5: is a scene file, not a frames folder: run sphrun on it first"
               COMMAND ${sphpost} ${fixtures}/scene/scene.h5 -o ${work}/scene_post --no-plots)
scree_app_test(sphpost.frame_instead_of_frames CODE 2 FIXTURE
               MATCH "frame_00001\\.h5: is a frame file, not a frames folder: pass the folder that holds it \\(.*fixtures/frames\\)"
               COMMAND ${sphpost} ${fixtures}/frames/frame_00001.h5 -o ${work}/frame_post --no-plots)
scree_app_test(sphpost.valid_frames CODE 0 FIXTURE
               COMMAND ${sphpost} ${fixtures}/frames -o ${work}/post --no-plots --quiet)

# An output folder holding an earlier run's frames is refused without --overwrite; --resume
# without a checkpoint creates no folder (issue 14; output_folder.sh says what it asserts).
add_test(NAME apps.sphrun.output_folder_of_an_earlier_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_folder.sh $<TARGET_FILE_DIR:sphrun>
                 ${case_file} ${work}/output_folder)
set_tests_properties(apps.sphrun.output_folder_of_an_earlier_run PROPERTIES LABELS unit TIMEOUT 300)

# SIGKILL mid-run, --resume, and the result must be bit-identical (issue 5).
add_test(NAME apps.sphrun.kill_and_resume_bit_identical
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE_DIR:sphrun>
                 ${case_file} ${work}/kill_resume)
set_tests_properties(apps.sphrun.kill_and_resume_bit_identical PROPERTIES LABELS unit TIMEOUT 300)
# The same with the leapfrog, which carries a half step and its next dt between steps.
add_test(NAME apps.sphrun.kill_and_resume_bit_identical_leapfrog
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE_DIR:sphrun>
                 ${case_file} ${work}/kill_resume_leapfrog time.integrator=leapfrog)
set_tests_properties(apps.sphrun.kill_and_resume_bit_identical_leapfrog
                     PROPERTIES LABELS unit TIMEOUT 300)

# Symmetry planes (issue 18): the column's quarter (symmetry: keep +x, keep +y) against the
# whole column, through the pipeline (symmetry.sh says what it asserts), and a quarter run
# killed and resumed, bit-identical (its mirror images are made afresh at each sort).
file(READ ${case_file} whole_column_text)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${case_file})
set(quarter_column ${CMAKE_CURRENT_BINARY_DIR}/quarter_column.yaml)
file(WRITE ${quarter_column}
     "${whole_column_text}\nsymmetry:\n  - {keep: +x}\n  - {keep: +y}\n")
add_test(NAME apps.pipeline.quarter_column_equals_the_whole
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/symmetry.sh $<TARGET_FILE_DIR:sphrun>
                 ${case_file} ${quarter_column} ${work}/symmetry)
set_tests_properties(apps.pipeline.quarter_column_equals_the_whole
                     PROPERTIES LABELS reference TIMEOUT 300)
add_test(NAME apps.sphrun.kill_and_resume_bit_identical_quarter
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE_DIR:sphrun>
                 ${quarter_column} ${work}/kill_resume_quarter dp=0.01)
set_tests_properties(apps.sphrun.kill_and_resume_bit_identical_quarter
                     PROPERTIES LABELS unit TIMEOUT 300)

# time.stop_at_rest (issue 18): the run ends where the deposit is at rest with the answer of
# the run to time.end (stop_at_rest.sh says what it asserts), and a run killed before it
# stops and resumed (its rest samples read back from its frames) stops at the same frame.
add_test(NAME apps.sphrun.stops_at_rest_with_the_same_answer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stop_at_rest.sh $<TARGET_FILE_DIR:sphrun>
                 ${case_file} ${work}/stop_at_rest)
set_tests_properties(apps.sphrun.stops_at_rest_with_the_same_answer
                     PROPERTIES LABELS reference TIMEOUT 300)
add_test(NAME apps.sphrun.kill_and_resume_bit_identical_stop_at_rest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE_DIR:sphrun>
                 ${case_file} ${work}/kill_resume_stop_at_rest time.end=1.0
                 time.output_interval=0.02 time.stop_at_rest=true)
set_tests_properties(apps.sphrun.kill_and_resume_bit_identical_stop_at_rest
                     PROPERTIES LABELS unit TIMEOUT 300)

# The wall loads as a time series (issue 14): rows per load interval, the momentum balance
# against the frames, and a run stopped by --max-steps and resumed writes the same loads.csv.
add_test(NAME apps.sphrun.loads_series
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/loads.sh $<TARGET_FILE_DIR:sphrun> ${case_file}
                 ${work}/loads)
set_tests_properties(apps.sphrun.loads_series PROPERTIES LABELS unit TIMEOUT 300)

# sphprep on meshes (issue 3): an empty mesh file given alone, an open mesh as a fill (the
# message names the file and the hole), a mesh wall case, and a lone chute STL (a case made
# up and written as case.yaml beside the scene).
scree_app_test(sphprep.empty_mesh_file CODE 2
               MATCH "empty\\.stl: the mesh file is empty"
               COMMAND ${sphprep} ${inputs}/empty.stl -o ${work}/empty_mesh)
scree_app_test(sphprep.open_mesh_as_fill CODE 2
               MATCH "open_fill\\.yaml:16: key 'fills\\.0\\.file'"
                     "chute\\.stl: a fill needs a closed mesh" "a hole of 4 edges at \\("
               COMMAND ${sphprep} ${inputs}/open_fill.yaml -o ${work}/open_fill)
scree_app_test(sphprep.mesh_wall_case CODE 0
               STDOUT_MATCH "chute: .*chute\\.stl: 2 triangles, open" "side: below"
               COMMAND ${sphprep} ${inputs}/mesh_wall.yaml -o ${work}/mesh_wall)
scree_app_test(sphprep.mesh_alone CODE 0
               STDOUT_MATCH "dp: 0\\.01 m" "layers below its surface" "upper end: -x end"
               COMMAND ${sphprep} ${inputs}/chute.stl -o ${work}/mesh_alone)

# Output failures and damaged checkpoints (issue 5): a read-only output folder (before the
# run and mid-run), the output folder deleted mid-run, a full disk (RLIMIT_FSIZE), a truncated
# and a bit-flipped checkpoint given to --resume. failures.sh says what each asserts.
foreach(mode read_only_folder folder_removed full_disk bad_checkpoint)
  add_test(NAME apps.sphrun.failure.${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/failures.sh $<TARGET_FILE_DIR:sphrun>
                   ${case_file} ${work}/failure_${mode} ${mode})
  set_tests_properties(apps.sphrun.failure.${mode} PROPERTIES LABELS unit TIMEOUT 300
                                                              SKIP_RETURN_CODE 77)
endforeach()

# Run guards triggered on purpose (issue 5): a grain inside a wall's layers (wall-crossing,
# exit 14) and sand running out of the domain (left-domain, exit 11), each stopping the run
# and, with guards.action: warn, going on with a count, which a resumed run carries on.
# guards.sh says what each asserts.
foreach(mode wall_crossing left_domain resume_counts)
  add_test(NAME apps.sphrun.guard.${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/guards.sh $<TARGET_FILE_DIR:sphrun> ${inputs}
                   ${work}/guard_${mode} ${mode})
  set_tests_properties(apps.sphrun.guard.${mode} PROPERTIES LABELS unit TIMEOUT 300)
endforeach()

# sphprep MESH runs to a result (issue 14): a chute drawn level with an obstacle, a world-frame
# pair of panels, a y-up solid; mesh_mode.sh says what each asserts.
foreach(mode chute panels y_up)
  add_test(NAME apps.sphprep.mesh_mode.${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mesh_mode.sh $<TARGET_FILE_DIR:sphrun>
                   ${PROJECT_SOURCE_DIR} ${work}/mesh_mode_${mode} ${mode})
  set_tests_properties(apps.sphprep.mesh_mode.${mode} PROPERTIES LABELS unit TIMEOUT 300)
endforeach()

# ParaView opens the scene's and the frames' XDMF files written from another working folder,
# and reads back what the HDF5 files hold (issue 14; paraview.sh says what it asserts). Label
# paraview: scripts/test runs it; it needs Debian's paraview (scripts/install-deps).
add_test(NAME apps.paraview.opens_scene_and_frames
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview.sh $<TARGET_FILE_DIR:sphrun>
                 ${inputs}/tiny.yaml ${work}/paraview)
set_tests_properties(apps.paraview.opens_scene_and_frames PROPERTIES LABELS paraview TIMEOUT 300)

# A block on an incline through sphprep and sphrun against the closed form (issue 15; label
# reference): sliding at zeta 30, delta 20 deg (a = 1.813 m/s^2 within 3 %, fitted over 0.3 s,
# 8 cm), and staying at zeta 15 under delta 20 (less than 0.2 dp in 0.5 s).
set(block_case ${inputs}/block_on_incline.yaml)
add_test(NAME apps.pipeline.block_slides_on_a_coulomb_floor
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/block_slide.py
                 $<TARGET_FILE_DIR:sphrun> ${block_case} ${work}/block_slides 30 20 0.3)
set_tests_properties(apps.pipeline.block_slides_on_a_coulomb_floor
                     PROPERTIES LABELS reference TIMEOUT 300)
add_test(NAME apps.pipeline.block_stays_on_a_coulomb_floor
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/block_slide.py
                 $<TARGET_FILE_DIR:sphrun> ${block_case} ${work}/block_stays 15 20 0.5)
set_tests_properties(apps.pipeline.block_stays_on_a_coulomb_floor
                     PROPERTIES LABELS reference TIMEOUT 300)
