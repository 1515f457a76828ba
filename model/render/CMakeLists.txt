# bumpsim_render: the rasterizer's arithmetic, texture maps and sampling, per-fragment shading,
# and the whole frame as a plain loop (the SystemC pipeline's reference).
add_library(bumpsim_render STATIC
  raster.cpp
  texture.cpp
  shading.cpp
  block_shading.cpp      # sampling, rotation, illumination of a batch; the threads that shade ahead
  preshaded_source.cpp   # a frame shaded before the simulation, played back (bench timing)
  reference_loop.cpp
  tile_sample.cpp        # sampled frames: the tiles drawn, the stratified estimate (sim.sample)
)
find_package(Threads REQUIRED)
target_link_libraries(bumpsim_render PUBLIC bumpsim_model bumpsim_surface Threads::Threads)
