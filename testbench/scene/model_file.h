// Meshes from files: Wavefront OBJ + MTL (libtinyobjloader) and glTF 2.0, .gltf or .glb
// (libtinygltf). Both give one mesh in the conventions of model/surface/mesh.h (v down the image,
// tangent w so that B = w N x T follows dP/dv) and the materials it uses; docs/scenes.md maps
// each file field. Errors are user_errors naming the file and what is wrong (exit 2).
#pragma once

#include "model/surface/material.h"
#include "model/surface/mesh.h"

#include <string>
#include <vector>

namespace bumpsim {

struct loaded_model {
    std::string path;
    mesh geometry;                    // validated; normals, uv and tangents where applicable
    std::vector<material> materials;  // geometry.material indexes these (a "default" one appended
                                      // when some faces name none)
    mesh_validation_report validation;
    std::vector<std::string> warnings;  // what was ignored or replaced, one line each
};

struct model_load_options {
    // Degenerate triangles: dropped and counted (default) or an error. Missing texture
    // coordinates on a mapped material: an error (default) or the material's maps dropped (a
    // warning says which).
    mesh_validation_options validation;
};

// By extension: .obj, .gltf, .glb (case-insensitive); anything else is a user_error.
loaded_model load_model_file(const std::string& path, const model_load_options& options = {});

// OBJ: faces triangulated as fans; vertices unified per (v, vt, vn) triple; v flipped
// (v = 1 - v_obj). A v/vt/vn line with a coordinate that is not a finite number (nan, inf,
// 1e999) is an error naming the line (tinyobjloader would read 0). MTL: Kd -> base_color,
// Ka, Ks -> ka, ks (largest component), Ns -> shininess, map_Kd -> colour texture,
// bump / map_bump (with -bm) -> height map, norm -> normal map (wins over bump).
loaded_model load_obj(const std::string& path, const model_load_options& options = {});

// glTF: the default scene's nodes (matrix or TRS, accumulated), every TRIANGLES primitive;
// POSITION, NORMAL, TEXCOORD_0, TANGENT (w negated: glTF's bitangent points up the image);
// baseColorFactor/baseColorTexture -> base_color/colour texture, normalTexture (scale) -> normal
// map. Textures: external files, or embedded (bufferView or data URI) bytes.
loaded_model load_gltf(const std::string& path, const model_load_options& options = {});

// Shared by both loaders. The folder part of `path` ("" for none, else ending in '/').
std::string folder_of(const std::string& path);
// Applies the missing-uv fallback (drops the maps of report.materials_without_uv, with a warning
// each) and checks that every texture file a material names exists (user_error otherwise).
void finish_materials(loaded_model& model);

}  // namespace bumpsim
