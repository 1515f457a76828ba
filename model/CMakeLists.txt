# The functional core: plain C++ (GLM), no SystemC.
# bumpsim_base: number formats and polar vectors, which the tables need too.
add_library(bumpsim_base STATIC fixed_point.cpp polar.cpp)
target_include_directories(bumpsim_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_base PUBLIC glm::glm)

# bumpsim_model: the rotation and illumination algorithms.
add_library(bumpsim_model STATIC
  datapath.cpp
  rotation.cpp
  rotation_angular.cpp
  illumination.cpp
)
target_link_libraries(bumpsim_model PUBLIC bumpsim_tables bumpsim_base)

# bumpsim_render: the rasterizer's arithmetic, texture maps and sampling, per-fragment shading,
# and the whole frame as a plain loop (the SystemC pipeline's reference).
add_library(bumpsim_render STATIC
  raster.cpp
  texture.cpp
  shading.cpp
  reference_loop.cpp
)
target_link_libraries(bumpsim_render PUBLIC bumpsim_model)

# bumpsim_surface: meshes, tangent frames, height and normal maps in the polar bump vector
# format, procedural textures (issue 4; plain C++, no file formats).
add_library(bumpsim_surface STATIC
  image.cpp
  mesh.cpp
  mesh_generators.cpp
  tangents.cpp
  bump_vector_map.cpp
  procedural_textures.cpp
)
target_link_libraries(bumpsim_surface PUBLIC bumpsim_model)
