# The bumpsim executable: CLI, configuration, scenes, reports.
add_executable(bumpsim
  main.cpp
)
set_target_properties(bumpsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(bumpsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim PRIVATE bumpsim_model CLI11::CLI11 nlohmann_json::nlohmann_json)
