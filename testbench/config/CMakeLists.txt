# bumpsim_config: the parameter registry (declared once; defaults -> TOML file -> --set), the
# named presets, and every output file written beside its final name and renamed on commit.
add_library(bumpsim_config STATIC
  parameters.cpp
  config_file.cpp
  presets.cpp       # named configurations (run --preset, compare)
  atomic_file.cpp   # output files: written beside the final name, renamed on commit
  toml_text.cpp     # every TOML file read through one parser, nesting limited
)
target_include_directories(bumpsim_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_config
  PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
