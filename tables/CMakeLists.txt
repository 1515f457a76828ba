# ROM tables: the table class, the generators of every table the units read, hex export.
add_library(bumpsim_tables STATIC
  lookup_table.cpp
  table_set.cpp
  hex_export.cpp
)
target_link_libraries(bumpsim_tables PUBLIC bumpsim_base)
# The generator version written into exported tables.
set_property(SOURCE hex_export.cpp APPEND PROPERTY
  COMPILE_DEFINITIONS BUMPSIM_VERSION="${PROJECT_VERSION}")
