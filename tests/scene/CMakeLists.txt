# tests/scene, two executables so that only the file tests pay OpenImageIO's start-up (about a
# second per process, and catch_discover_tests runs one process per TEST_CASE):
#  test_surface: meshes, tangent frames, bump vector maps, procedural textures (bumpsim_surface);
#  test_scene: OBJ + MTL, glTF, image files, the world map, image comparison (bumpsim_scene).
add_executable(test_surface
  main.cpp
  test_mesh.cpp
  test_tangents.cpp
  test_bump_vector_map.cpp
  test_procedural.cpp
)
target_include_directories(test_surface PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_surface PRIVATE bumpsim_surface Catch2::Catch2)
bumpsim_test_timeout(timeout 60)
catch_discover_tests(test_surface TEST_PREFIX "surface/" PROPERTIES TIMEOUT ${timeout})

add_executable(test_scene
  main.cpp
  scene_test_support.cpp
  test_obj_loader.cpp
  test_gltf_loader.cpp
  test_image_files.cpp
  test_world_map.cpp
  test_image_compare.cpp
)
target_include_directories(test_scene PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_scene PRIVATE bumpsim_test_support bumpsim_scene PkgConfig::OIIO Catch2::Catch2)
bumpsim_test_timeout(timeout 60)
catch_discover_tests(test_scene TEST_PREFIX "scene/" PROPERTIES TIMEOUT ${timeout})

# test_scene_file: scene files and the built-in scenes (testbench/scene/scene_file.h, scene_builder.h;
# bumpsim_run, hence SystemC's sc_main stub).
add_executable(test_scene_file
  main.cpp
  scene_test_support.cpp
  test_scene_file.cpp
  ${PROJECT_SOURCE_DIR}/testbench/sc_main_stub.cpp
)
target_include_directories(test_scene_file PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_scene_file PRIVATE bumpsim_test_support bumpsim_run Catch2::Catch2)
target_compile_definitions(test_scene_file PRIVATE SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
bumpsim_test_timeout(timeout 60)
catch_discover_tests(test_scene_file TEST_PREFIX "scene_file/" PROPERTIES TIMEOUT ${timeout})
