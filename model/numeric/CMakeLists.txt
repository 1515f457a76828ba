# model/numeric: number formats (fixed point) and polar vectors: plain C++ (GLM), no SystemC,
# and what tables/ may use without a folder cycle.
add_library(bumpsim_base STATIC fixed_point.cpp polar.cpp)
target_include_directories(bumpsim_base PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(bumpsim_base PUBLIC glm::glm)
