# bumpsim_config: the parameter registry (declared once; defaults -> TOML file -> --set).
add_library(bumpsim_config STATIC parameters.cpp config_file.cpp)
target_include_directories(bumpsim_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_config
  PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus)

# bumpsim_files: every output file written beside its final name and renamed on commit.
add_library(bumpsim_files STATIC atomic_file.cpp)
target_include_directories(bumpsim_files PUBLIC ${PROJECT_SOURCE_DIR})

# The bumpsim executable: CLI, configuration, scenes, reports.
add_executable(bumpsim
  main.cpp
  csv_reader.cpp         # CSV input: columns by name, errors as FILE:LINE:COLUMN
  polar_csv.cpp          # polar vectors in CSV columns, validated; exact output rows
  unit_options.cpp       # --algorithm, --tables, widths, Phong options
  op_report.cpp          # op counts per call, text and JSON
  rotate_command.cpp     # bumpsim rotate
  shade_command.cpp      # bumpsim shade
  tables_command.cpp     # bumpsim tables ($readmemh export)
  sampling.cpp           # deterministic, portable random directions
  unit_evaluation.cpp    # algorithms x configurations against reference
  eval_report.cpp        # Markdown tables and JSON of the evaluation
  eval_command.cpp       # bumpsim eval, the default job
)
set_target_properties(bumpsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(bumpsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim PRIVATE bumpsim_model bumpsim_config bumpsim_files CLI11::CLI11 nlohmann_json::nlohmann_json)

# bumpsim_sweep: `bumpsim sweep` and `sweep-merge` (docs/sweeps.md): spec expansion, worker
# processes, results, merge, plots. The git revision for manifests is taken at configure time.
set(BUMPSIM_GIT_REVISION unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE git_result
    OUTPUT_VARIABLE git_revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(git_result EQUAL 0 AND git_revision)
    set(BUMPSIM_GIT_REVISION ${git_revision})
  endif()
endif()
add_library(bumpsim_sweep STATIC
  sweep_values.cpp sweep_spec.cpp sweep_process.cpp sweep_pool.cpp sweep_results.cpp
  sweep_run.cpp sweep_merge.cpp sweep_plot.cpp sweep_command.cpp)
target_include_directories(bumpsim_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_sweep
  PUBLIC bumpsim_config bumpsim_files CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus bumpsim_scene)  # bumpsim_scene: frame comparison
set_source_files_properties(sweep_run.cpp PROPERTIES COMPILE_DEFINITIONS
  "BUMPSIM_VERSION=\"${PROJECT_VERSION}\";BUMPSIM_GIT_REVISION=\"${BUMPSIM_GIT_REVISION}\"")
set_source_files_properties(sweep_plot.cpp PROPERTIES COMPILE_DEFINITIONS
  "BUMPSIM_PLOT_SCRIPT=\"${PROJECT_SOURCE_DIR}/traces/plot_sweep.py\"")
target_link_libraries(bumpsim PRIVATE bumpsim_sweep)

# bumpsim_scene: files around the surface core (issue 4): OBJ + MTL, glTF, image files, bump and
# colour maps from them, the world map, image comparison (docs/scenes.md).
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
add_library(bumpsim_scene STATIC
  image_files.cpp        # OpenImageIO in and out; atomic writes
  model_file.cpp         # load_model_file: by extension; shared finishing
  obj_loader.cpp         # Wavefront OBJ + MTL (tinyobjloader)
  gltf_loader.cpp        # glTF 2.0 .gltf / .glb (tinygltf)
  surface_maps.cpp       # a material's bump map (polar) and colour texture
  world_map.cpp          # Fig. 15's Earth image or its stand-in
  image_compare.cpp      # PSNR, errors, false-colour difference, montage
  image_codec.cpp        # loads libbumpsim_oiio.so on first use (dlopen)
)
target_include_directories(bumpsim_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_scene
  PUBLIC bumpsim_surface nlohmann_json::nlohmann_json
  PRIVATE tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF ${CMAKE_DL_LIBS})
# OpenImageIO only in this module, loaded on first image use: a process that touches no image
# file never loads OIIO's ~266 shared libraries (testbench/image_codec.h). Built beside bumpsim.
add_library(bumpsim_oiio MODULE image_codec_oiio.cpp)
set_target_properties(bumpsim_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(bumpsim_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_oiio PRIVATE PkgConfig::OIIO)
add_dependencies(bumpsim_scene bumpsim_oiio)
target_compile_definitions(bumpsim_scene PRIVATE
  "BUMPSIM_IMAGE_MODULE_BUILD_PATH=\"$<TARGET_FILE:bumpsim_oiio>\"")

# bumpsim_run (issue 3): `bumpsim run` and `config --dump` around the SystemC pipeline: the
# run parameters, the built-in scenes, the report. sc_main_stub.cpp: libsystemc wants an
# sc_main; the executables have their own main().
add_library(bumpsim_run STATIC pipeline_parameters.cpp scene.cpp scene_catalog.cpp report.cpp frame_run.cpp
  presets.cpp  # presets: named configurations (run --preset, compare)
  frame_progress.cpp)  # progress line of run, compare, replay on a terminal
target_include_directories(bumpsim_run PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)  # frame_progress: a host thread
target_link_libraries(bumpsim_run PRIVATE Threads::Threads)
target_link_libraries(bumpsim_run PUBLIC bumpsim_tlm bumpsim_config bumpsim_files bumpsim_scene nlohmann_json::nlohmann_json)
# Scene files (TOML) and the builder shared by them and the built-in scenes (docs/scenes.md).
target_sources(bumpsim_run PRIVATE scene_file.cpp scene_builder.cpp)
target_link_libraries(bumpsim_run PRIVATE tomlplusplus::tomlplusplus)
target_sources(bumpsim PRIVATE run_command.cpp sc_main_stub.cpp)
target_sources(bumpsim PRIVATE compare_command.cpp)  # bumpsim compare (docs/compare.md)
# Per-fragment outputs (--fragments-csv, --record-fragments) and bumpsim replay (docs/replay.md).
target_sources(bumpsim_run PRIVATE fragment_record.cpp fragment_csv.cpp fragment_capture.cpp)
# Trace files of bumpsim run: --vcd, --perfetto, --stl (docs/traces.md).
target_sources(bumpsim_run PRIVATE trace_writers.cpp trace_outputs.cpp)
target_sources(bumpsim PRIVATE replay_command.cpp)
target_link_libraries(bumpsim PRIVATE bumpsim_run)
# bumpsim_bench: SystemC pipeline vs bare loop, fragments/s (on demand, not a test).
add_executable(bumpsim_bench bench_pipeline.cpp sc_main_stub.cpp)
set_target_properties(bumpsim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(bumpsim_bench PRIVATE bumpsim_run)
