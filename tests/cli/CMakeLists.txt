# tests/cli: the bumpsim executable's unit-level subcommands end to end (bash + coreutils + awk).
set(cli_tests
  rotate_worked_cases rotate_bit_accurate rotate_tangent rotate_missing_column
  rotate_not_a_number rotate_out_of_range rotate_bad_options rotate_keeps_old_output
  shade_small_csv shade_bad_input tables_hex eval_small
  run_scene_file run_bad_scene_file  # bumpsim run --scene FILE.toml (docs/scenes.md)
  replay_traces                      # bumpsim replay --perfetto --stl (docs/replay.md, docs/traces.md)
  output_paths_are_safe              # symlinks, devices, folders, two outputs on one path
  interrupted_run_leaves_nothing     # SIGINT/SIGTERM/SIGHUP during a run, compare, replay
  image_module_on_demand             # OpenImageIO loaded on the first image only (testbench/image_codec.h)
  progress_terminal_only             # run/compare/replay progress on a terminal only (frame_progress.h)
  trace_headers_escaped              # names in trace headers escaped (traces/trace_writers.h)
  folders_as_inputs                  # a folder where a file is read: named as a folder
  non_utf8_paths                     # a scene or configuration path that is not UTF-8: refused first
  replay_record_inputs               # a record from a pipe; a record whose scene is gone
  threads_same_outputs               # host.threads 1, 2, 7: identical outputs (model/render/block_shading.h)
  cost_command                       # bumpsim cost, --table1, the cost section of report.json
  stress_command)                    # bumpsim stress: deterministic tables, bad options refused
foreach(t IN LISTS cli_tests)
  add_test(NAME cli.${t}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.sh $<TARGET_FILE:bumpsim>
            ${CMAKE_CURRENT_BINARY_DIR}/work/${t} ${t})
  bumpsim_test_timeout(timeout 120)
  set_tests_properties(cli.${t} PROPERTIES TIMEOUT ${timeout} LABELS cli)
endforeach()
# Hostile input: also run under the sanitizer build by `./setup.sh test` (tests/fuzz/README.md).
set(hostile_cli_tests
  rotate_missing_column rotate_not_a_number rotate_out_of_range rotate_bad_options rotate_keeps_old_output
  shade_bad_input run_bad_scene_file output_paths_are_safe interrupted_run_leaves_nothing
  trace_headers_escaped folders_as_inputs non_utf8_paths replay_record_inputs)
foreach(t IN LISTS hostile_cli_tests)
  set_tests_properties(cli.${t} PROPERTIES LABELS "cli;hostile")
endforeach()
