# bumpsim_cost: the hardware cost model (area, critical-path delay, energy) and the designs
# the paper compares against (Table 1). Plain C++, no SystemC.
add_library(bumpsim_cost STATIC
  hardware_cost.cpp      # unit costs -> area, delay, energy
  design_inventory.cpp   # what a configured VRU and IU instantiate
  table1.cpp             # Table 1: every design's counts, the model's beside the paper's
)
target_link_libraries(bumpsim_cost PUBLIC bumpsim_model)
