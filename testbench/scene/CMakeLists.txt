# bumpsim_scene: scenes around the surface core (docs/scenes.md): the built-in scenes and
# scene files (TOML) with the builder they share, OBJ + MTL, glTF, image files, bump and colour
# maps from them, the world map, image comparison.
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(PNG REQUIRED)
# The built-in scenes are the files scenes/builtin/*.toml, embedded as raw strings in a
# generated builtin_scenes.cpp (regenerated when a file changes or one is added).
file(GLOB builtin_scene_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/builtin/*.toml)
list(SORT builtin_scene_files)
set(builtin_scenes_cpp ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenes.cpp)
add_custom_command(OUTPUT ${builtin_scenes_cpp}
  COMMAND ${CMAKE_COMMAND} "-DSCENES=${builtin_scene_files}" -DOUTPUT=${builtin_scenes_cpp}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenes.cmake
  DEPENDS ${builtin_scene_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenes.cmake
  COMMENT "Embedding scenes/builtin/*.toml" VERBATIM)
add_library(bumpsim_scene STATIC
  scene.cpp              # the built-in scenes by name
  ${builtin_scenes_cpp}  # their text, from scenes/builtin/*.toml
  scene_catalog.cpp      # a scene by name or file
  scene_file.cpp         # scene files (TOML)
  scene_builder.cpp      # shared by scene files and the built-in scenes
  image_files.cpp        # OpenImageIO in and out; atomic writes
  model_file.cpp         # load_model_file: by extension; shared finishing
  obj_loader.cpp         # Wavefront OBJ + MTL (tinyobjloader)
  gltf_loader.cpp        # glTF 2.0 .gltf / .glb (tinygltf)
  surface_maps.cpp       # a material's bump map (polar) and colour texture
  world_map.cpp          # Fig. 15's Earth image or its stand-in
  image_compare.cpp      # PSNR, errors, false-colour difference, montage
  image_codec.cpp        # loads libbumpsim_oiio.so on first use (dlopen)
)
target_include_directories(bumpsim_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_scene
  PUBLIC bumpsim_surface bumpsim_render bumpsim_config bumpsim_png nlohmann_json::nlohmann_json
  PRIVATE tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF tomlplusplus::tomlplusplus ${CMAKE_DL_LIBS})
# PNG out through libpng: frame.png without OpenImageIO. A library of its own, so that the
# sweep tests' fake worker writes its frame.png with the same code.
add_library(bumpsim_png STATIC png_writer.cpp)
target_include_directories(bumpsim_png PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_png PUBLIC bumpsim_surface PRIVATE PNG::PNG)
# OpenImageIO only in this module, loaded on first image use: a process that touches no image
# file never loads OIIO's ~266 shared libraries (testbench/scene/image_codec.h). Built beside bumpsim.
add_library(bumpsim_oiio MODULE image_codec_oiio.cpp)
set_target_properties(bumpsim_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(bumpsim_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_oiio PRIVATE PkgConfig::OIIO)
add_dependencies(bumpsim_scene bumpsim_oiio)
target_compile_definitions(bumpsim_scene PRIVATE
  "BUMPSIM_IMAGE_MODULE_BUILD_PATH=\"$<TARGET_FILE:bumpsim_oiio>\"")
