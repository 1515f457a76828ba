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
