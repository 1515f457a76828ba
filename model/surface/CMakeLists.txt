# bumpsim_surface: meshes, tangent frames, height and normal maps in the polar bump vector
# format, procedural textures (plain C++, no file formats).
add_library(bumpsim_surface STATIC
  image.cpp
  mesh.cpp
  mesh_generators.cpp
  tangents.cpp
  bump_vector_map.cpp
  procedural_textures.cpp
)
target_link_libraries(bumpsim_surface PUBLIC bumpsim_model)
