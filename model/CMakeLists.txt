# The functional core: plain C++ (GLM), no SystemC.
add_subdirectory(numeric)  # number formats and polar vectors, which the tables need too
add_subdirectory(surface)  # meshes, tangent frames, bump vector maps, procedural textures
add_subdirectory(render)   # rasterizer arithmetic, texture sampling, shading, the reference loop

# bumpsim_model: the rotation and illumination algorithms.
add_library(bumpsim_model STATIC
  datapath.cpp
  rotation.cpp
  rotation_angular.cpp
  illumination.cpp
)
target_link_libraries(bumpsim_model PUBLIC bumpsim_tables bumpsim_base)

add_subdirectory(cost)  # the hardware cost model and Table 1 (needs bumpsim_model)
