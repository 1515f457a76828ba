# Writes OUTPUT, a C++ file holding every SCENES file (a ;-list of .toml paths) as a raw string
# in builtin_scene_files[] (testbench/scene/builtin_scenes.h). Run at build time.
set(body "")
set(count 0)
foreach(path IN LISTS SCENES)
  get_filename_component(name ${path} NAME_WE)
  file(READ ${path} text)
  string(FIND "${text}" ")bumpsim_scene\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${path}: contains the raw-string delimiter )bumpsim_scene\"")
  endif()
  string(APPEND body "    {\"${name}\", R\"bumpsim_scene(${text})bumpsim_scene\"},\n")
  math(EXPR count "${count} + 1")
endforeach()
set(content "// Generated from scenes/builtin/*.toml by testbench/scene/embed_scenes.cmake: do not edit.
#include \"testbench/scene/builtin_scenes.h\"

namespace bumpsim {

const builtin_scene_file builtin_scene_files[] = {
${body}};
const std::size_t builtin_scene_file_count = ${count};

}  // namespace bumpsim
")
file(WRITE ${OUTPUT}.tmp "${content}")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
