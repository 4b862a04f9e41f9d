# Tests with real processes: cosim + mock partners, driven by cases.py (one scene per case).
set(CASES
  integration_mock_pair_serial
  integration_mock_pair_parallel
  integration_mock_pair_3d_subcycles
  integration_python_fluid
  integration_tcp_transport
  fault_tcp_intruder_is_ignored
  integration_curve_transport
  integration_fluid_only_starts_no_solid
  integration_solid_only_starts_no_fluid
  fault_partner_exits
  fault_partner_hangs
  fault_other_partner_dies
  fault_oversized_message
  fault_implausible_stable_step
  fault_wrong_protocol_version
  fault_wrong_session_token
  fault_nan_in_solid_state
  fault_partner_reports_error
  fault_missing_executable
  fault_orchestrator_killed
  fault_interrupted_writes_checkpoint
  fault_signal_while_partner_hangs
  fault_stopped_before_any_checkpoint
  restart_serial_bitwise
  restart_parallel_bitwise
  restart_refuses_corrupt_checkpoint
  restart_refuses_modified_scene
  restart_finds_partners_beside_the_original_scene
  restart_checks_the_manifest_against_its_files
  restart_keeps_later_checkpoints_until_it_writes_one
  restart_dem_bitwise
  restart_dem_fixed_bitwise
  restart_kinematic_bed_bitwise
  restart_every_scene_bitwise
  integration_dem_subcycles
  fault_dem_initial_overlap
  fault_dem_step_above_limit
  restart_isph_bitwise
  restart_isph_amg_bitwise
  integration_isph_fluid_only
  fault_isph_ppe_not_converging
  fault_isph_speed_bound
  fault_isph_region_outside_tank
  fault_resolution_beyond_memory
  restart_from_an_older_checkpoint
  restart_coupled_bitwise
  restart_probes_bitwise
  fault_probe_not_measured
  integration_coupled_schemes_agree
  scene_refuses_to_mix_runs
  scene_overwrite_deletes_only_what_cosim_wrote
  scene_refuses_a_run_folder_path_too_long
  scene_every_bad_scene_is_refused_naming_file_line_and_key
  scene_cli_refuses_bad_scene
  scene_foreign_partner_checks_its_own_section
  bench_accuracy_cost_pipeline)
foreach(case ${CASES})
  string(REGEX REPLACE "^([a-z]+)_(.*)$" "\\1.\\2" test_name ${case})
  add_test(NAME ${test_name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cases.py
                   ${CMAKE_BINARY_DIR}/bin ${case})
  set_tests_properties(${test_name} PROPERTIES TIMEOUT 180)
endforeach()
