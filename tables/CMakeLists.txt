# ROM tables: the table class, the generators of every table the units read, hex export.
add_library(bumpsim_tables STATIC
  lookup_table.cpp
  table_set.cpp
)
target_link_libraries(bumpsim_tables PUBLIC bumpsim_base)
