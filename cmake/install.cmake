# cmake --install: the headers and the model, tables and tlm libraries with an exported CMake
# package, so that another SystemC platform can take the units (examples/embed):
#   find_package(bumpsim) -> bumpsim::numeric, bumpsim::tables, bumpsim::model,
#   bumpsim::surface, bumpsim::render, bumpsim::tlm
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(bumpsim_installed_libraries
  bumpsim_base:numeric bumpsim_tables:tables bumpsim_model:model
  bumpsim_surface:surface bumpsim_render:render bumpsim_tlm:tlm)
foreach(entry IN LISTS bumpsim_installed_libraries)
  string(REPLACE ":" ";" pair ${entry})
  list(GET pair 0 target)
  list(GET pair 1 export_name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  add_library(bumpsim::${export_name} ALIAS ${target})
  install(TARGETS ${target} EXPORT bumpsimTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

# The headers of those libraries, in the tree's layout (#include "tlm/pipeline.h"). The tlm
# headers include the trace tap's interface (traces/trace_tap.h, traces/fragment_tap.h).
foreach(dir model tables tlm)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir}
    FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/traces/trace_tap.h ${PROJECT_SOURCE_DIR}/traces/fragment_tap.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/traces)

set(bumpsim_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/bumpsim)
install(EXPORT bumpsimTargets NAMESPACE bumpsim:: DESTINATION ${bumpsim_package_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bumpsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/bumpsimConfig.cmake INSTALL_DESTINATION ${bumpsim_package_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bumpsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/bumpsimConfig.cmake ${PROJECT_BINARY_DIR}/bumpsimConfigVersion.cmake
  DESTINATION ${bumpsim_package_dir})
