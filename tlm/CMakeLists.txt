# The SystemC/TLM-2.0 modules around the core: memories, texel cache, the four units, the
# top-level pipeline, its statistics. The trace tap they call is in traces/trace_tap.h.
add_library(bumpsim_tlm STATIC
  statistics.cpp
  parameter_set.cpp  # what a module declares its configuration keys with
  memory.cpp
  texel_cache.cpp
  texel_stream.cpp
  fragment_batch.cpp
  pipeline_unit.cpp
  rasterizer.cpp
  bump_vector_fetch.cpp
  vector_rotation_unit.cpp
  illumination_unit.cpp
  pipeline.cpp
  pipeline_stats.cpp
  pipeline_parameters.cpp  # the configuration keys of the pipeline and its instances
  frame_sampler.cpp  # sampled frames: per-tile figures, the extrapolated totals (sim.sample)
  cycle_reference.cpp  # the cycle-stepped timing reference (sim.timing = cycle)
  cycle_reference_workload.cpp  # its workload, from the functional core
)
target_include_directories(bumpsim_tlm PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(bumpsim_tlm PUBLIC bumpsim_render bumpsim_model PkgConfig::SYSTEMC)
