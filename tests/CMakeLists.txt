find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(vdem_unit_tests
  test_analytic.cpp
  test_analytic_friction.cpp
  test_case_config.cpp
  test_checkpoint.cpp
  test_checks.cpp
  test_contact_history.cpp
  test_contact_network.cpp
  test_contact_laws.cpp
  test_cylinder_walls.cpp
  test_material_pairs.cpp
  test_mesh_walls.cpp
  test_moving_walls.cpp
  test_wall_motion.cpp
  test_friction.cpp
  test_damping.cpp
  test_energy.cpp
  test_engine.cpp
  test_event_clamp.cpp
  test_fixed_particles.cpp
  test_periodic.cpp
  test_gas.cpp
  test_gravity_and_walls.cpp
  test_harness_helpers.cpp
  test_insertion.cpp
  test_integrators.cpp
  test_neighbor.cpp
  test_outlets.cpp
  test_end_state.cpp
  test_probes.cpp
  test_progress.cpp
  test_registry.cpp
  test_scene_yaml.cpp
  test_trajectory_csv.cpp
  test_stability.cpp
  test_study.cpp
  test_suite.cpp
  test_vtk_output.cpp
  test_walls.cpp)
target_link_libraries(vdem_unit_tests PRIVATE vdem::verification ParaViewVTK::IO GTest::gtest_main
                      ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
target_include_directories(vdem_unit_tests PRIVATE ${HDF5_INCLUDE_DIRS}) # to alter a checkpoint
target_compile_definitions(vdem_unit_tests PRIVATE VDEM_DATA_ROOT="${VDEM_DATA_ROOT}")
gtest_discover_tests(vdem_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The command line: bad scene files give one line on stderr and exit code 2; an unstable run
# exits 3 and says so; a good scene runs.
set(bad_dir "${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenes")
set(bad_scenes
  missing_end_time "end_time: missing required key"
  negative_radius "particles\\[0\\]\\.radius: must be > 0"
  negative_density "materials\\[0\\]\\.density: must be > 0"
  negative_stiffness "contact\\.k_n: must be > 0"
  negative_friction "contact\\.tangential\\.friction: must be a finite number >= 0, got -0\\.2"
  spin_without_friction "particles\\[0\\]\\.angular_velocity: no contact law here exerts torques"
  restitution_above_one "contact\\.e_n: must be in \\(0, 1"
  unknown_key "contact\\.friction: unknown key"
  unknown_integrator "integrator: unknown integrator 'leapfrog'"
  wrong_type "contact\\.k_n: must be a number"
  overlaps_floor "particles\\[0\\]\\.position: overlaps wall 'z_min'"
  outside_box "particles\\[0\\]\\.position: centre is outside the walls"
  syntax_error ":[0-9]+: \\(syntax\\)"
  fast_impact "time_step: fast impact: a particle can move 1.5[0-9]* radii in one step"
  unstable_step "time_step: unstable step: .*limit 1.93.*must be below"
  coincident_particles "particles\\[1\\]\\.position: has the same centre as particles\\[0\\]"
  gas_collision_time_rule "time_step: the scene has no possible contact.*give time_step\\.value"
  gas_unstable_step "time_step: unstable step: the gas drag .*symplectic_euler's stable limit 2.*must be below"
  gas_unknown_drag "gas\\.drag: unknown drag law 'ergun'"
  # Hostile input (issue 12): each refused with the key and the real problem.
  too_many_threads "threads: must be from 1 to 1024, got 100000"
  end_time_too_far "time_step: end_time 1e\\+308 s at a step of 1.46621e-05 s is more steps than a double can count"
  too_many_steps "time_step: end_time 3 s at a step of 1e-300 s is 3e\\+300 steps, more than the 1e\\+12"
  step_underflows "time_step: the step underflows to 0 s \\(9.88e-324 of a collision time of 0.0147 s\\)"
  duplicate_key ":17: end_time: given twice, on lines 16 and 17"
  duplicate_nested_key ":13: particles\\[0\\]\\.radius: given twice on line 13 \\(columns [0-9]+ and [0-9]+\\)"
  every_time_below_resolution "outputs\\.trajectory_csv\\.every_time: 1e-320 s is below the resolution"
  csv_is_pvd "outputs\\.trajectory_csv\\.file: 'out/csv_is_pvd/particles\\.pvd' is a file of the VTK series"
  csv_is_contacts_pvd "outputs\\.trajectory_csv\\.file: 'out/csv_is_contacts/contacts\\.pvd' is a file of the VTK series"
  vtk_contacts_not_a_flag "outputs\\.vtk\\.contacts: must be true or false"
  empty_csv_name ":18: outputs\\.trajectory_csv\\.file: must not be empty"
  tiny_density "materials\\[0\\]\\.density: 1e-320 kg/m\\^3 is below the smallest normal double"
  tiny_radius "particles\\[0\\]\\.radius: 1e-200 m with materials\\[0\\]\\.density 2600 kg/m\\^3 gives a mass of 0 kg, which underflows"
  old_overlap_key "allow_initial_wall_overlap: replaced by allow_initial_overlap"
  far_particles "particles\\[0\\]\\.position: a coordinate of 1e\\+308 m is too far from the origin"
  pair_overlap "particles\\[1\\]\\.position: overlaps particles\\[0\\] at start by 0.1 m"
  particle_file_garbage "particles\\.file: .*garbage\\.xyzr:3: 'oops' after 'x y z r'"
  particle_file_dev_zero "particles\\.file: '/dev/zero' is not a regular file"
  particle_file_directory "particles\\.file: '.*bad_scenes/\\.' is a directory"
  checkpoint_no_cadence "checkpoint: missing required key: every_steps or every_time"
  checkpoint_empty_file "checkpoint\\.file: must not be empty"
  checkpoint_unknown_key "checkpoint\\.every: unknown key"
  checkpoint_is_csv "checkpoint\\.file: 'out/bad/run\\.csv' is the trajectory CSV"
  energy_not_a_flag ":15: energy: must be true or false"
  belt_along_normal ":7: walls\\[0\\]\\.plane\\.surface_velocity: must lie in the plane \\(its component along the normal is 0\\.1 m/s\\)")
while(bad_scenes)
  list(POP_FRONT bad_scenes name regex)
  add_test(NAME cli.bad_scene.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:vdem>;run;${bad_dir}/${name}.yaml"
            -DEXPECT_CODE=2 "-DEXPECT_STDERR=${name}\\.yaml.*${regex}" -DONE_LINE=ON
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
  set_tests_properties(cli.bad_scene.${name} PROPERTIES LABELS unit)
endwhile()

# A write error names the file (fmt alone says "cannot write to file").
add_test(NAME cli.trajectory_on_a_full_device
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:vdem>;run;--quiet;${bad_dir}/csv_full_device.yaml"
          -DEXPECT_CODE=2 "-DEXPECT_STDERR=^error: /dev/full: cannot be written: No space left on device"
          -DONE_LINE=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
# More threads than a run may use, from the environment (OpenMP reads it once, at start).
add_test(NAME cli.too_many_threads_from_the_environment
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=${CMAKE_COMMAND};-E;env;OMP_NUM_THREADS=100000;$<TARGET_FILE:vdem>;run;${CMAKE_CURRENT_SOURCE_DIR}/data/good_scene.yaml"
          -DEXPECT_CODE=2
          "-DEXPECT_STDERR=good_scene\\.yaml: OMP_NUM_THREADS \\(environment\\): 100000 is more than the 1024 threads a run may use"
          -DONE_LINE=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(cli.trajectory_on_a_full_device cli.too_many_threads_from_the_environment
                     PROPERTIES LABELS unit)

add_test(NAME cli.unreadable_scene
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:vdem>;run;${bad_dir}/no_such_file.yaml"
          -DEXPECT_CODE=2 "-DEXPECT_STDERR=no_such_file\\.yaml: \\(file\\): cannot be opened"
          -DONE_LINE=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
add_test(NAME cli.unstable_run_exits_3
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;run;${CMAKE_CURRENT_SOURCE_DIR}/data/tunnelling.yaml"
          -DEXPECT_CODE=3 "-DEXPECT_STDERR=unstable run at t = .*radii in one step" -DONE_LINE=ON
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
add_test(NAME cli.unknown_case
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:vdem>;verify;DEM99" -DEXPECT_CODE=2
          "-DEXPECT_STDERR=unknown case 'DEM99'" -DONE_LINE=ON
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
# vdem bench times a one-particle scene without a search (what tools/bench/dem02.py runs) and
# names the searches it knows when given another.
add_test(NAME cli.bench_without_search
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;bench;${VDEM_DATA_ROOT}/data/scenes/dem02.yaml;--steps;1000;--search;none;--threads;1;--json"
          -DEXPECT_CODE=0 "-DEXPECT_STDOUT=\"search\": \"none\", \"threads\": 1, \"steps\": 1000"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
add_test(NAME cli.bench_unknown_search
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;bench;${VDEM_DATA_ROOT}/data/scenes/dem02.yaml;--search;octree"
          -DEXPECT_CODE=2 "-DEXPECT_STDERR=--search: unknown search 'octree' \\(known: none, all_pairs"
          -DONE_LINE=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(cli.bench_without_search cli.bench_unknown_search PROPERTIES LABELS unit)
add_test(NAME cli.run_good_scene
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;run;${CMAKE_CURRENT_SOURCE_DIR}/data/good_scene.yaml"
          -DEXPECT_CODE=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
# A scene with a gas and no contact runs as it is (DEM06's scene: settling in an updraft).
add_test(NAME cli.run_gas_scene
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;run;${PROJECT_SOURCE_DIR}/verification/cases/dem06_terminal_velocity/scene.yaml;--quiet"
          -DEXPECT_CODE=0 "-DEXPECT_STDOUT=^finished at t = 0.35"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(cli.unreadable_scene cli.unstable_run_exits_3 cli.unknown_case
                     cli.run_good_scene cli.run_gas_scene PROPERTIES LABELS unit)

# vdem run shows its progress on stderr (io/progress.hpp): not a terminal here, so plain lines
# (one a second with --progress-every 1, the run takes a few seconds); none with --quiet.
set(progress_line "progress: t = [0-9.e+]+ / 1000 s \\([0-9.]+ %\\), [0-9.]+[kM]? steps/s, elapsed [0-9.hms]+, left ~[0-9.hms]+\n")
add_test(NAME cli.run_progress_lines
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;run;${CMAKE_CURRENT_SOURCE_DIR}/data/progress_run.yaml;--progress-every;1"
          -DEXPECT_CODE=0 "-DEXPECT_STDERR=^(${progress_line})+$"
          "-DEXPECT_STDOUT=^finished at t = 1000 s"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
add_test(NAME cli.run_quiet_no_progress
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;run;${CMAKE_CURRENT_SOURCE_DIR}/data/progress_run.yaml;--progress-every;1;--quiet"
          -DEXPECT_CODE=0 "-DEXPECT_STDERR=^$" "-DEXPECT_STDOUT=^finished at t = 1000 s"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(cli.run_progress_lines cli.run_quiet_no_progress PROPERTIES LABELS unit
                     TIMEOUT 120)

# vdem verify --all (harness/suite.hpp), on a few fast cases so the tests stay short: one table,
# progress lines on stderr (none with --quiet), the same results on 1 and 2 jobs, exit 1 with the
# failed points listed when a point fails, and one-line errors for what it cannot do.
set(suite_progress "\\[ *[0-9]+/[0-9]+\\] [A-Z_0-9]+ \\[[a-z_0-9]+\\] [^ ]+ PASS; elapsed [^,]+, left ~[^\n]+\n")
add_test(NAME cli.verify_all_selection
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;verify;--all;--case;FREE_FALL;--case;HEADON;--jobs;2;--csv;${CMAKE_CURRENT_BINARY_DIR}/suite/selection/summary.csv"
          -DEXPECT_CODE=0 "-DEXPECT_STDERR=^(${suite_progress})+$"
          "-DEXPECT_STDOUT=^case +variant +points +sweep +worst/limit +measured +limit +wall s +worst check\nFREE_FALL +default +4/4 +- +[^\n]+\nHEADON +default +7/7 +- [^\n]+\n\n11 of 11 points pass, 2 of 2 case variants, 0 of 0 sweeps; [^\n]+ on 2 jobs [^\n]+verdict PASS\n"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
add_test(NAME cli.verify_all_quiet
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;verify;--all;--case;FREE_FALL;--quiet;--csv;${CMAKE_CURRENT_BINARY_DIR}/suite/quiet/summary.csv"
          -DEXPECT_CODE=0 "-DEXPECT_STDERR=^$" "-DEXPECT_STDOUT=verdict PASS"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
add_test(NAME cli.verify_all_same_results_on_1_and_2_jobs
  COMMAND ${CMAKE_COMMAND} -DVDEM=$<TARGET_FILE:vdem> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/suite/jobs
          "-DCASES=FREE_FALL;HEADON;SPHERE_PLANE;DEM03;STAB_FAST"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/suite_jobs_agree.cmake)
add_test(NAME cli.verify_all_failed_point_exits_1
  COMMAND ${CMAKE_COMMAND} -DVDEM=$<TARGET_FILE:vdem> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/suite/failing
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/suite_failing_point.cmake)
# name, the arguments after `verify` (separated by |), what stderr says
set(suite_errors
  unknown_case "--all|--case|DEM99" "--case: unknown case 'DEM99' \\(see vdem list\\)"
  no_case "--quiet" "give a case name \\(see vdem list\\) or --all"
  case_and_all "DEM02|--all" "give a case name or --all, not both"
  point_with_all "--all|--point|kn5e5.en0.9" "--point, --variant and --sweep-only apply to one case"
  jobs_without_all "DEM02|--jobs|2" "--case and --jobs go with --all"
  zero_jobs "--all|--jobs|0" "--jobs: must be >= 1, got 0")
while(suite_errors)
  list(POP_FRONT suite_errors name arguments regex)
  string(REPLACE "|" ";" arguments "${arguments}")
  add_test(NAME cli.verify_all_error.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:vdem>;verify;${arguments}" -DEXPECT_CODE=2
            "-DEXPECT_STDERR=^error: [^\n]*${regex}" -DONE_LINE=ON
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
  set_tests_properties(cli.verify_all_error.${name} PROPERTIES LABELS unit)
endwhile()
set_tests_properties(cli.verify_all_selection cli.verify_all_quiet
                     cli.verify_all_same_results_on_1_and_2_jobs cli.verify_all_failed_point_exits_1
                     PROPERTIES LABELS unit TIMEOUT 120)

# Where vdem finds its data (apps/data_root.hpp): in the build tree build/share/vdem, beside
# build/apps/vdem; --data-root and $VDEM_DATA_ROOT override it, and a wrong one is named.
add_test(NAME cli.data_root_in_build_tree
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=${CMAKE_COMMAND};-E;env;--unset=VDEM_DATA_ROOT;$<TARGET_FILE:vdem>;list"
          -DEXPECT_CODE=0 "-DEXPECT_STDOUT=data root: ${PROJECT_BINARY_DIR}/share/vdem\n"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
add_test(NAME cli.data_root_option_not_found
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;--data-root;${CMAKE_CURRENT_BINARY_DIR}/no_such_root;list"
          -DEXPECT_CODE=2
          "-DEXPECT_STDERR=no_such_root does not hold data/ and verification/cases/ \\(given by --data-root\\)"
          -DONE_LINE=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
add_test(NAME cli.data_root_environment_not_found
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=${CMAKE_COMMAND};-E;env;VDEM_DATA_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/data;$<TARGET_FILE:vdem>;verify;DEM02"
          -DEXPECT_CODE=2
          "-DEXPECT_STDERR=tests/data does not hold .* \\(given by the environment variable VDEM_DATA_ROOT\\)"
          -DONE_LINE=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(cli.data_root_in_build_tree cli.data_root_option_not_found
                     cli.data_root_environment_not_found PROPERTIES LABELS unit)

# cmake --install gives a working PREFIX/bin/vdem: run from elsewhere, it finds PREFIX/share/vdem.
add_test(NAME install.prefix_runs_from_anywhere
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install/prefix
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install/work
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
set_tests_properties(install.prefix_runs_from_anywhere PROPERTIES LABELS unit TIMEOUT 300)

add_test(NAME cli.interrupt_keeps_series_whole
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/interrupt_keeps_series_whole.sh $<TARGET_FILE:vdem>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/long_run.yaml ${CMAKE_CURRENT_BINARY_DIR}/interrupt)
add_test(NAME cli.sigterm_keeps_series_whole
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/interrupt_keeps_series_whole.sh $<TARGET_FILE:vdem>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/long_run.yaml ${CMAKE_CURRENT_BINARY_DIR}/sigterm TERM)
# Checkpoints: SIGTERM a run, resume it, compare with the uninterrupted run; outputs on a device
# that fills up (root only: it mounts a small tmpfs; skipped otherwise).
add_test(NAME cli.sigterm_then_resume_is_bit_identical
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sigterm_then_resume.sh $<TARGET_FILE:vdem>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/checkpointed_bed.yaml ${CMAKE_CURRENT_BINARY_DIR}/resume)
add_test(NAME cli.resume_refuses_another_scene
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/resume_refusals.sh $<TARGET_FILE:vdem>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/checkpointed_bed.yaml ${CMAKE_CURRENT_BINARY_DIR}/refusals)
add_test(NAME cli.outputs_on_a_filling_device
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/full_device.sh $<TARGET_FILE:vdem>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/checkpointed_bed.yaml ${CMAKE_CURRENT_BINARY_DIR}/full_device)
set_tests_properties(cli.interrupt_keeps_series_whole cli.sigterm_keeps_series_whole
                     cli.sigterm_then_resume_is_bit_identical cli.resume_refuses_another_scene
                     PROPERTIES LABELS unit TIMEOUT 120)
set_tests_properties(cli.outputs_on_a_filling_device PROPERTIES LABELS unit TIMEOUT 120
                     SKIP_RETURN_CODE 77)

# ParaView itself opens what we write (label paraview; skipped, not passed, without ParaView).
add_test(NAME paraview.pvbatch_round_trip
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/pvbatch_round_trip.sh $<TARGET_FILE:vdem>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paraview)
set_tests_properties(paraview.pvbatch_round_trip PROPERTIES LABELS paraview SKIP_RETURN_CODE 77
                     TIMEOUT 300)

# The contact network opened in ParaView (label paraview), at rest: each particle's force is its
# contacts' sum to 1e-6 of the largest force. Velocity Verlet applied the dashpots at the
# half-kicked velocity, the report uses the frame's (doc/physics.md section 14); at rest the two
# differ by the bed's residual accelerations: measured 1.6e-8 at t = 3 s, where a contact
# missing or counted twice would be 1e-2 or more.
add_test(NAME paraview.contact_network
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/contacts_round_trip.sh $<TARGET_FILE:vdem>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paraview_contacts 3.0 1e-6)
set_tests_properties(paraview.contact_network PROPERTIES LABELS paraview SKIP_RETURN_CODE 77
                     TIMEOUT 300)

# Moving walls opened in ParaView (label paraview): walls.pvd's frames hold the walls where their
# motion has taken them (doc/physics.md section 23).
add_test(NAME paraview.moving_walls
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/moving_walls_round_trip.sh $<TARGET_FILE:vdem>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paraview_moving_walls)
set_tests_properties(paraview.moving_walls PROPERTIES LABELS paraview SKIP_RETURN_CODE 77
                     TIMEOUT 300)

# The stability map: every integrator's runs over (omega0 dt, e_n) against its limit curve
# (doc/stability.md); vdem exits non-zero when a run disagrees away from the curve.
add_test(NAME stability.map_matches_limit_curve
  COMMAND vdem stability-map --csv ${CMAKE_CURRENT_BINARY_DIR}/stability_map.csv)
set_tests_properties(stability.map_matches_limit_curve PROPERTIES LABELS stability)

# The framework's layers read one way: no include goes sideways or up (tools/layers).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers.includes_go_down_only
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/layers/check_layers.py)
set_tests_properties(layers.includes_go_down_only PROPERTIES LABELS unit)

# The example scene of a moving wall surface, run as a user runs it (doc/physics.md section 16).
add_test(NAME scenes.conveyor
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/conveyor_scene.py
          $<TARGET_FILE:vdem> ${PROJECT_SOURCE_DIR}/data/scenes/conveyor.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/conveyor)
set_tests_properties(scenes.conveyor PROPERTIES LABELS unit TIMEOUT 300)

# The example scene of insertion: both blocks placed (645 steel spheres at a solid fraction of
# 0.15, 2000 glass ones), and the bed falls for 0.05 s.
add_test(NAME scenes.insert_bed
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;run;--quiet;${PROJECT_SOURCE_DIR}/data/scenes/insert_bed.yaml;--output-dir;${CMAKE_CURRENT_BINARY_DIR}/insert_bed"
          -DEXPECT_CODE=0 "-DEXPECT_STDOUT=and 2635 more particles.*11 VTK frames"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(scenes.insert_bed PROPERTIES LABELS unit TIMEOUT 300)
# Its end state (outputs.end_state) read back by a second scene, as a user starts a run from a
# settled bed (io/end_state.hpp).
add_test(NAME scenes.end_state_restart
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/end_state_restart.py
          $<TARGET_FILE:vdem> ${PROJECT_SOURCE_DIR}/data/scenes/insert_bed.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/end_state_restart)
set_tests_properties(scenes.end_state_restart PROPERTIES LABELS unit TIMEOUT 300)

# The example scene of periodic boundaries: a chute periodic along x and y, 400 spheres inserted
# without overlap through the faces, run for 0.1 s (doc/physics.md section 19).
add_test(NAME scenes.periodic_chute
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;run;--quiet;${PROJECT_SOURCE_DIR}/data/scenes/periodic_chute.yaml;--output-dir;${CMAKE_CURRENT_BINARY_DIR}/periodic_chute"
          -DEXPECT_CODE=0 "-DEXPECT_STDOUT=and 390 more particles.*11 VTK frames"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(scenes.periodic_chute PROPERTIES LABELS unit TIMEOUT 300)

# The example scene of a cylinder wall: 400 spheres inserted into a drum turning between two end
# plates, run for 0.5 s; the drum's work is in the energy balance (doc/physics.md section 20).
add_test(NAME scenes.rotating_drum
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;run;--quiet;${PROJECT_SOURCE_DIR}/data/scenes/rotating_drum.yaml;--output-dir;${CMAKE_CURRENT_BINARY_DIR}/rotating_drum"
          -DEXPECT_CODE=0 "-DEXPECT_STDOUT=and 390 more particles.*fed in by moving wall surfaces.*51 VTK frames"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(scenes.rotating_drum PROPERTIES LABELS unit TIMEOUT 300)

# The example scene of an outlet: 800 spheres poured into a silo whose floor plate has an
# orifice; those that fall through leave through the outlet below, each a row of discharge.csv
# (doc/physics.md section 21).
add_test(NAME scenes.silo
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/silo_scene.py
          $<TARGET_FILE:vdem> ${PROJECT_SOURCE_DIR}/data/scenes/silo.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/silo)
set_tests_properties(scenes.silo PROPERTIES LABELS unit TIMEOUT 300)

# The example scene of a mesh wall: 400 spheres poured into a hopper read from an STL file leave
# through its orifice (doc/physics.md section 22).
add_test(NAME scenes.mesh_hopper
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/mesh_hopper_scene.py
          $<TARGET_FILE:vdem> ${PROJECT_SOURCE_DIR}/data/scenes/mesh_hopper.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/mesh_hopper)
set_tests_properties(scenes.mesh_hopper PROPERTIES LABELS unit TIMEOUT 600)

# The example scene of moving walls: 300 spheres in a box whose floor vibrates at Gamma = 3,
# stirred by a turning paddle (a mesh), run for 0.4 s; the walls are a series of their own
# (walls.pvd) and their work is in the energy balance (doc/physics.md section 23).
add_test(NAME scenes.vibrated_bed
  COMMAND ${CMAKE_COMMAND}
          "-DCOMMAND=$<TARGET_FILE:vdem>;run;${PROJECT_SOURCE_DIR}/data/scenes/vibrated_bed.yaml;--output-dir;${CMAKE_CURRENT_BINARY_DIR}/vibrated_bed"
          -DEXPECT_CODE=0 "-DEXPECT_STDOUT=walls.pvd.*and 290 more particles.*fed in by moving wall surfaces.*41 VTK frames"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(scenes.vibrated_bed PROPERTIES LABELS unit TIMEOUT 300)

# The fuzzers' dictionary lists the scene keys io/scene_yaml.cpp allows, regenerated from it
# (tools/fuzz/make_dict.py): a key added to the loader and not to fuzz/scene.dict fails here.
add_test(NAME fuzz.scene_dict_up_to_date
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/fuzz/make_dict.py --check)
set_tests_properties(fuzz.scene_dict_up_to_date PROPERTIES LABELS unit)

# What tools/report/make_report.py reads from vdem's CSV files and derives from them
# (tools/report/report_data.py), on the small files of tests/data/report/: no run, no figure.
add_test(NAME report.parsing
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/report/test_report_data.py)
set_tests_properties(report.parsing PROPERTIES LABELS unit)
