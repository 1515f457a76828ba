// glTF 2.0 (.gltf, .glb) through libtinygltf (model_file.h).
#include "testbench/scene/model_file.h"

#include "model/surface/tangents.h"
#include "model/errors.h"
#include "testbench/config/atomic_file.h"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>


#include <algorithm>
#include <cmath>
#include <exception>
#include <cctype>
#include <cstring>
#include <filesystem>

namespace bumpsim {
namespace {

// tinygltf would decode images with stb_image; bumpsim decodes them with OpenImageIO later, so
// the loader keeps the file's bytes as they are.
bool keep_encoded(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                  const unsigned char* bytes, int size, void*) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

// Limits of what a glTF file may ask for (docs/scenes.md): elements per accessor, and the
// specification's largest byte stride.
constexpr size_t max_accessor_elements = size_t(1) << 24;
constexpr int max_byte_stride = 252;

struct gltf_context {
    const tinygltf::Model& g;
    const std::string& path;
    [[noreturn]] void fail(const std::string& what) const { throw user_error(path + ": " + what); }
};

// The accessor's elements as doubles, `components` per element (integers normalised when the
// accessor says so).
std::vector<double> read_accessor(const gltf_context& c, int index, int components, const std::string& what) {
    if (index < 0 || size_t(index) >= c.g.accessors.size()) c.fail(what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = c.g.accessors[index];
    if (a.sparse.isSparse) c.fail(what + ": sparse accessors are not supported");
    const int have = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    if (have != components)
        c.fail(what + ": accessor " + std::to_string(index) + " has " + std::to_string(have) + " components, expected " +
               std::to_string(components));
    // Every size is checked before anything is allocated: a count that would wrap or exhaust
    // memory is refused with the limit it exceeds.
    if (a.count > max_accessor_elements)
        c.fail(what + ": accessor " + std::to_string(index) + " has " + std::to_string(a.count) +
               " elements, more than the limit of " + std::to_string(max_accessor_elements));
    if (a.bufferView < 0) return std::vector<double>(a.count * size_t(components), 0.0);  // glTF: zeros
    if (size_t(a.bufferView) >= c.g.bufferViews.size()) c.fail(what + ": buffer view does not exist");
    const tinygltf::BufferView& view = c.g.bufferViews[a.bufferView];
    if (view.buffer < 0 || size_t(view.buffer) >= c.g.buffers.size()) c.fail(what + ": buffer does not exist");
    const std::vector<unsigned char>& data = c.g.buffers[view.buffer].data;
    const int size = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    const int stride = a.ByteStride(view);
    if (size <= 0 || stride <= 0 || stride > max_byte_stride)
        c.fail(what + ": accessor " + std::to_string(index) + ": bad component type or byte stride " +
               std::to_string(stride) + " (glTF allows 4 to " + std::to_string(max_byte_stride) + ")");
    const size_t element_bytes = size_t(size) * components;
    if (view.byteStride != 0 && size_t(stride) < element_bytes)
        c.fail(what + ": accessor " + std::to_string(index) + ": byte stride " + std::to_string(stride) +
               " is smaller than one element (" + std::to_string(element_bytes) + " bytes)");
    // count <= 2^24 and stride <= 252: no product below can wrap.
    const size_t need = a.count == 0 ? 0 : (a.count - 1) * size_t(stride) + element_bytes;
    if (a.byteOffset > view.byteLength || need > view.byteLength - a.byteOffset ||
        view.byteOffset > data.size() || view.byteOffset + a.byteOffset > data.size() ||
        need > data.size() - view.byteOffset - a.byteOffset)
        c.fail(what + ": accessor " + std::to_string(index) + " reaches past the end of its buffer");
    const size_t start = view.byteOffset + a.byteOffset;
    std::vector<double> out(a.count * size_t(components), 0.0);
    for (size_t e = 0; e < a.count; ++e)
        for (int k = 0; k < components; ++k) {
            const unsigned char* p = &data[start + e * stride + size_t(k) * size];
            double v = 0.0;
            switch (a.componentType) {
                case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); v = f; break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: v = *p; if (a.normalized) v /= 255.0; break;
                case TINYGLTF_COMPONENT_TYPE_BYTE: v = int8_t(*p); if (a.normalized) v = std::max(v / 127.0, -1.0); break;
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t s; std::memcpy(&s, p, 2); v = s; if (a.normalized) v /= 65535.0; break; }
                case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t s; std::memcpy(&s, p, 2); v = s; if (a.normalized) v = std::max(v / 32767.0, -1.0); break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t u; std::memcpy(&u, p, 4); v = u; break; }
                default: c.fail(what + ": unsupported component type " + std::to_string(a.componentType));
            }
            out[e * components + k] = v;
        }
    return out;
}

glm::dmat4 local_matrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());  // column-major, as glm
    glm::dmat4 m(1.0);
    if (n.translation.size() == 3) m[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
    if (n.rotation.size() == 4)
        m = m * glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
    if (n.scale.size() == 3) m = m * glm::scale(glm::dmat4(1.0), glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    return m;
}

std::string uri_decode(const std::string& s) {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() && std::isxdigit((unsigned char)s[i + 1]) && std::isxdigit((unsigned char)s[i + 2])) {
            out += char(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

texture_ref texture_of(const gltf_context& c, int texture, const std::string& folder) {
    if (texture < 0 || size_t(texture) >= c.g.textures.size()) c.fail("texture " + std::to_string(texture) + " does not exist");
    const int source = c.g.textures[texture].source;
    if (source < 0 || size_t(source) >= c.g.images.size())
        c.fail("texture " + std::to_string(texture) + " has no image source bumpsim can read");
    const tinygltf::Image& img = c.g.images[source];
    texture_ref t;
    if (img.bufferView >= 0 || img.uri.empty() || img.uri.rfind("data:", 0) == 0) {
        t.encoded = img.image;
        t.mime_type = img.mimeType;
        t.description = c.path + " image " + std::to_string(source);
        if (t.encoded.empty()) c.fail("embedded image " + std::to_string(source) + " is empty");
    } else {
        const std::string file = uri_decode(img.uri);
        t.description = file;
        t.path = file[0] == '/' ? file : folder + file;
    }
    return t;
}

material material_of(const gltf_context& c, const tinygltf::Material& gm, const std::string& folder,
                     std::vector<std::string>& warnings) {
    material m;
    m.name = gm.name.empty() ? "unnamed" : gm.name;
    const auto& pbr = gm.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() >= 3) m.base_color = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]};
    // Phong from PBR (docs/scenes.md): alpha = roughness^2, n = 2 / alpha^2 - 2 in [1, 256].
    const double alpha = std::max(1e-3, pbr.roughnessFactor * pbr.roughnessFactor);
    m.ka = 0.1;
    m.kd = 1.0;
    m.ks = 0.5 * (1.0 - pbr.roughnessFactor);
    m.shininess = std::clamp(2.0 / (alpha * alpha) - 2.0, 1.0, 256.0);
    auto texcoord0 = [&](int set, const char* what) {
        if (set != 0) warnings.push_back("material '" + m.name + "': " + what + " uses TEXCOORD_" + std::to_string(set) +
                                         "; bumpsim reads TEXCOORD_0");
    };
    if (pbr.baseColorTexture.index >= 0) {
        m.color_map = texture_of(c, pbr.baseColorTexture.index, folder);
        texcoord0(pbr.baseColorTexture.texCoord, "baseColorTexture");
    }
    if (gm.normalTexture.index >= 0) {
        m.bump = bump_kind::normal;
        m.bump_map = texture_of(c, gm.normalTexture.index, folder);
        m.bump_scale = gm.normalTexture.scale;
        texcoord0(gm.normalTexture.texCoord, "normalTexture");
    }
    return m;
}

struct primitive_loader {
    const gltf_context& c;
    const model_load_options& options;
    const std::vector<bool>& needs_uv;
    int default_material;
    loaded_model& model;
    bool used_default = false;

    void add(const tinygltf::Primitive& p, const glm::dmat4& world, const std::string& where) {
        if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES) {
            model.warnings.push_back(where + ": mode " + std::to_string(p.mode) + " is not TRIANGLES; skipped");
            return;
        }
        auto attribute = [&](const char* name) {
            const auto it = p.attributes.find(name);
            return it == p.attributes.end() ? -1 : it->second;
        };
        if (attribute("POSITION") < 0) c.fail(where + ": no POSITION attribute");
        mesh piece;
        const auto pos = read_accessor(c, attribute("POSITION"), 3, where + " POSITION");
        for (size_t i = 0; i < pos.size(); i += 3) piece.positions.push_back({pos[i], pos[i + 1], pos[i + 2]});
        if (attribute("NORMAL") >= 0) {
            const auto n = read_accessor(c, attribute("NORMAL"), 3, where + " NORMAL");
            for (size_t i = 0; i < n.size(); i += 3) piece.normals.push_back({n[i], n[i + 1], n[i + 2]});
        }
        if (attribute("TEXCOORD_0") >= 0) {
            const auto t = read_accessor(c, attribute("TEXCOORD_0"), 2, where + " TEXCOORD_0");
            for (size_t i = 0; i < t.size(); i += 2) piece.uv.push_back({t[i], t[i + 1]});
        }
        if (attribute("TANGENT") >= 0) {
            const auto t = read_accessor(c, attribute("TANGENT"), 4, where + " TANGENT");
            for (size_t i = 0; i < t.size(); i += 4) piece.tangents.push_back({t[i], t[i + 1], t[i + 2], -t[i + 3]});
        }
        if (p.indices >= 0) {
            const std::vector<double> indices = read_accessor(c, p.indices, 1, where + " indices");
            for (size_t k = 0; k < indices.size(); ++k) {
                const double i = indices[k];
                if (!(i >= 0.0 && i <= 4294967295.0) || i != std::floor(i))  // a signed or float accessor
                    c.fail(where + " indices: element " + std::to_string(k) +
                           " is not a vertex index (negative, fractional or past 2^32; indices are unsigned integers)");
                piece.indices.push_back(static_cast<uint32_t>(i));
            }
        } else {
            for (size_t i = 0; i < piece.positions.size(); ++i) piece.indices.push_back(uint32_t(i));
        }
        int mat = p.material;
        if (mat >= default_material)
            c.fail(where + ": material " + std::to_string(mat) + " does not exist (the file has " +
                   std::to_string(default_material) + " materials)");
        if (mat < 0) {
            mat = default_material;
            used_default = true;
        }
        piece.material.assign(piece.indices.size() / 3, mat);
        if (!piece.has_uv() && !piece.tangents.empty()) piece.tangents.clear();  // no map can use them
        mesh_validation_report r;
        try {
            r = prepare_mesh(piece, needs_uv, options.validation);
        } catch (const user_error& e) {
            c.fail(where + ": " + e.what());
        }
        if (!piece.has_uv()) {  // merged meshes carry uv and tangents everywhere
            piece.uv.assign(piece.vertex_count(), glm::dvec2(0.0));
            generate_tangents(piece);
        }
        if (r.degenerate_dropped)
            model.warnings.push_back(where + ": " + std::to_string(r.degenerate_dropped) + " degenerate triangle(s) dropped");
        auto& v = model.validation;
        v.degenerate_dropped += r.degenerate_dropped;
        v.normals_generated = v.normals_generated || r.normals_generated;
        v.tangents_generated = v.tangents_generated || r.tangents_generated;
        for (int id : r.materials_without_uv)
            if (std::find(v.materials_without_uv.begin(), v.materials_without_uv.end(), id) == v.materials_without_uv.end())
                v.materials_without_uv.push_back(id);
        transform_mesh(piece, world);
        append_mesh(model.geometry, piece);
    }

    void node(int index, const glm::dmat4& parent, int depth) {
        if (index < 0 || size_t(index) >= c.g.nodes.size()) c.fail("node " + std::to_string(index) + " does not exist");
        if (depth > 64) c.fail("node hierarchy deeper than 64 (a cycle?)");
        const tinygltf::Node& n = c.g.nodes[index];
        const glm::dmat4 world = parent * local_matrix(n);
        if (n.mesh >= 0 && !(std::fabs(glm::determinant(glm::dmat3(world))) > 0.0))
            c.fail("node " + std::to_string(index) + ": its transform is singular (a zero scale?): the mesh would vanish");
        if (n.mesh >= 0) {
            if (size_t(n.mesh) >= c.g.meshes.size()) c.fail("node " + std::to_string(index) + ": mesh does not exist");
            const tinygltf::Mesh& gm = c.g.meshes[n.mesh];
            for (size_t p = 0; p < gm.primitives.size(); ++p)
                add(gm.primitives[p], world, "mesh '" + gm.name + "' (" + std::to_string(n.mesh) + ") primitive " + std::to_string(p));
        }
        for (int child : n.children) node(child, world, depth + 1);
    }
};

// tinygltf's file reads (the .gltf itself and every buffer it names), refusing what is not a
// regular file or is larger than any model bumpsim takes, before a byte is allocated.
constexpr uint64_t max_model_file_bytes = uint64_t(1) << 30;

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    if (const std::string problem = input_file_problem(path, "a glTF file", input_access::regular_file);
        !problem.empty()) {
        if (err) *err += problem + "\n";
        return false;
    }
    std::error_code ec;
    if (uint64_t(std::filesystem::file_size(path, ec)) > max_model_file_bytes) {
        if (err) *err += path + " is larger than the limit of " + std::to_string(max_model_file_bytes) + " bytes\n";
        return false;
    }
    return tinygltf::ReadWholeFile(out, err, path, nullptr);
}

}  // namespace

loaded_model load_gltf(const std::string& path, const model_load_options& options) {
    require_input_file(path, "a glTF file", input_access::regular_file);  // tinygltf reads it by its size
    tinygltf::Model g;
    tinygltf::TinyGLTF reader;
    reader.SetImageLoader(keep_encoded, nullptr);
    reader.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &read_whole_file,
                           &tinygltf::WriteWholeFile, nullptr});
    std::string err, warn;
    const bool binary = path.size() >= 4 && (path.compare(path.size() - 4, 4, ".glb") == 0 || path.compare(path.size() - 4, 4, ".GLB") == 0);
    bool ok = false;
    try {  // tinygltf indexes some malformed files with vector::at (std::out_of_range)
        ok = binary ? reader.LoadBinaryFromFile(&g, &err, &warn, path) : reader.LoadASCIIFromFile(&g, &err, &warn, path);
    } catch (const std::exception& e) {
        throw user_error(path + ": cannot parse glTF (" + e.what() + ")");
    }
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    if (!ok) throw user_error(path + ": " + (err.empty() ? std::string("cannot parse glTF") : err));

    loaded_model model;
    model.path = path;
    const std::string folder = folder_of(path);
    const gltf_context c{g, path};
    for (const auto& gm : g.materials) model.materials.push_back(material_of(c, gm, folder, model.warnings));
    const int default_material = int(model.materials.size());
    model.materials.push_back(material{});
    std::vector<bool> needs_uv;
    for (const material& m : model.materials) needs_uv.push_back(m.needs_uv());

    primitive_loader load{c, options, needs_uv, default_material, model};
    if (!g.scenes.empty()) {
        if (g.defaultScene >= 0 && size_t(g.defaultScene) >= g.scenes.size())
            c.fail("scene " + std::to_string(g.defaultScene) + " does not exist (the file has " +
                   std::to_string(g.scenes.size()) + " scenes)");
        const int scene = g.defaultScene >= 0 ? g.defaultScene : 0;
        for (int n : g.scenes[scene].nodes) load.node(n, glm::dmat4(1.0), 0);
    } else {
        for (size_t m = 0; m < g.meshes.size(); ++m)
            for (size_t p = 0; p < g.meshes[m].primitives.size(); ++p)
                load.add(g.meshes[m].primitives[p], glm::dmat4(1.0), "mesh " + std::to_string(m) + " primitive " + std::to_string(p));
    }
    if (model.geometry.triangle_count() == 0) throw user_error(path + ": no triangles in the scene");
    if (!load.used_default) model.materials.pop_back();
    std::sort(model.validation.materials_without_uv.begin(), model.validation.materials_without_uv.end());
    finish_materials(model);
    return model;
}

}  // namespace bumpsim
