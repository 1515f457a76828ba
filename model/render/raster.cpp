#include "model/render/raster.h"
#include "model/errors.h"
#include "model/surface/tangents.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace bumpsim {

interpolation_mode parse_interpolation_mode(const std::string& name) {
    if (name == "angular") return interpolation_mode::angular;
    if (name == "cartesian") return interpolation_mode::cartesian;
    throw user_error("unknown interpolation mode '" + name +
                     "' (one of: angular, cartesian)");
}

const char* interpolation_mode_name(interpolation_mode m) {
    return m == interpolation_mode::angular ? "angular" : "cartesian";
}

namespace {

constexpr double pole_epsilon = 1e-9;   // radians: theta this close to 0 or pi is a pole
constexpr double max_screen = 1 << 19;  // pixels: vertices farther off-screen drop the triangle

bool on_pole(const polar& p) { return p.theta < pole_epsilon || p.theta > pi - pole_epsilon; }

double wrap_signed_radians(double x) { return x - two_pi * std::floor(x / two_pi + 0.5); }

// The twist angles of a triangle's corners unwrapped along the shortest arcs. A corner whose N
// is on a pole while another's is not takes the mean of the others, as its phi does: its twist
// was measured against the phi = 0 frame, not the one interpolated across the triangle. (A
// triangle wholly on the pole keeps its own: the rotation uses that same phi = 0 frame.)
void set_twist(const double (&in)[3], const bool (&pole)[3], double (&out)[3]) {
    const bool mixed = (pole[0] || pole[1] || pole[2]) && !(pole[0] && pole[1] && pole[2]);
    auto defined_at = [&](int i) { return !std::isnan(in[i]) && !(mixed && pole[i]); };
    int ref = -1;
    for (int i = 0; i < 3 && ref < 0; ++i)
        if (defined_at(i)) ref = i;
    double sum = 0.0;
    int defined = 0;
    for (int i = 0; i < 3; ++i)
        if (ref >= 0 && defined_at(i)) {
            out[i] = in[ref] + wrap_signed_radians(in[i] - in[ref]);
            sum += out[i];
            ++defined;
        }
    for (int i = 0; i < 3; ++i)
        if (ref < 0 || !defined_at(i)) out[i] = defined ? sum / defined : 0.0;
}

// The corner values of a vector attribute, in the channels it is interpolated in (`out`: the
// channels of corner i at out[i * stride ..]): angular, phi and theta, phi unwrapped along the
// shortest arcs (a corner on a pole takes the mean phi of the others); cartesian, x, y and z.
void set_vector_channels(const glm::dvec3 (&v)[3], interpolation_mode mode, double* out, size_t stride) {
    if (mode == interpolation_mode::cartesian) {
        for (int i = 0; i < 3; ++i)
            for (int c = 0; c < 3; ++c) out[i * stride + c] = v[i][c];
        return;
    }
    polar p[3];
    for (int i = 0; i < 3; ++i) p[i] = to_polar(v[i]);
    int ref = -1;
    for (int i = 0; i < 3 && ref < 0; ++i)
        if (!on_pole(p[i])) ref = i;
    double phi[3] = {};
    double sum = 0.0;
    int defined = 0;
    for (int i = 0; i < 3; ++i)
        if (ref >= 0 && !on_pole(p[i])) {
            phi[i] = p[ref].phi + wrap_signed_radians(p[i].phi - p[ref].phi);
            sum += phi[i];
            ++defined;
        }
    const double pole_phi = defined ? sum / defined : 0.0;
    for (int i = 0; i < 3; ++i) {
        out[i * stride] = ref < 0 || on_pole(p[i]) ? pole_phi : phi[i];
        out[i * stride + 1] = p[i].theta;
    }
}

// The polar vector of its interpolated channels v (set_vector_channels).
template <interpolation_mode mode>
polar vector_of_channels(const double* v) {
    if constexpr (mode == interpolation_mode::cartesian)
        return to_polar(glm::dvec3(v[0], v[1], v[2]));
    else
        return {wrap_phi(v[0]), std::clamp(v[1], 0.0, pi)};
}

constexpr size_t channels_per_vector(interpolation_mode mode) {
    return mode == interpolation_mode::cartesian ? 3 : 2;
}

}  // namespace

// What the depth pass needs of a triangle: its edges, depth and pixel bounding box.
struct raster_core::triangle_setup {
    // Edge i (opposite vertex i) is E_i = a_i X + b_i Y + c_i in sub-pixels, kept as its value at
    // the centre of pixel (0, 0) and its steps per pixel (the same integers; the record's size
    // counts: a dense mesh's setups are walked block by block).
    bool owns[3];              // top-left rule: samples exactly on edge i belong to it
    int64_t least_e[3];        // a sample is inside edge i when E_i >= least_e[i] (owns: 0, else 1)
    int64_t step_x[3];         // E_i's change from one pixel to the next in x: a_i 2^subpixel_bits
    int64_t step_y[3];         // and in y: b_i 2^subpixel_bits
    int64_t rise_x[3], rise_y[3];  // max(0, step_x[i]), max(0, step_y[i]): E_i's greatest gain per pixel step
    int64_t e_origin[3];       // E_i at the centre of pixel (0, 0): E_i there is e_origin + step_x x + step_y y
    double inv_area2 = 0.0;    // 1 / (twice the signed area), sub-pixel units
    double inv_w[3], depth[3];
    int x0, y0, x1, y1;  // pixel bounding box, inclusive, clipped to the screen
    int object = 0;
    // Its attributes in attributes_, or no_attributes for a triangle that covers no sample: a
    // triangle smaller than a pixel is depth-tested like any other (it covers nothing, so it
    // wins nothing), but what a fragment interpolates is neither set up nor kept for it.
    uint32_t attributes = no_attributes;

    // Barycentric weights (screen-space) of a sample whose edge values are e.
    void screen_weights(const int64_t (&e)[3], double (&w)[3]) const {
        for (int i = 0; i < 3; ++i) w[i] = static_cast<double>(e[i]) * inv_area2;
    }
    // The depth at weights w (screen-space: depth is affine on the screen).
    double depth_at(const double (&w)[3]) const { return w[0] * depth[0] + w[1] * depth[1] + w[2] * depth[2]; }
};

// What a visible fragment of a triangle interpolates: its channels, in channels_ from
// first_channel, corner 0's then corner 1's then corner 2's, each corner's channel_count values
// u, v, the twist (unwrapped along the shortest arcs), then N, L of each light, H of each light
// when the object is specular (channels_per_vector each, set_vector_channels). One loop over the
// channels interpolates them all (the compiler vectorises it).
struct raster_core::triangle_attributes {
    static constexpr size_t u = 0, v = 1, twist = 2, first_vector = 3;
    static constexpr size_t max_channels = first_vector + (1 + 2 * max_lights) * 3;
    glm::dvec3 position[3], tangent[3];  // per-fragment vectors only
    uint32_t first_channel = 0, channel_count = 0;
    bool has_tangents = false;
    int8_t handedness = 1;
    int light_count = 1;
    bool specular = false;
    bool needs_uv = true, needs_twist = true;  // raster_options::every_field or a map reads them
};

namespace {

using setup = raster_core::triangle_setup;

// Set up one triangle's edges, depth and bounding box; false when it is culled or dropped
// (counted). `order` is the corners' order that makes its area positive.
using corners = std::array<const scene_vertex*, 3>;
bool set_up(const scene_data& scene, const corners& corner, int object, const raster_options& o,
            setup& s, int (&order)[3], raster_counts& counts) {
    const int width = scene.width, height = scene.height;
    const double scale = std::ldexp(1.0, o.subpixel_bits);
    int64_t sx[3], sy[3];
    order[0] = 0, order[1] = 1, order[2] = 2;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec4& c = corner[i]->clip;
        if (!(c.w > 1e-12)) { ++counts.triangles_dropped; return false; }
        const double xs = (c.x / c.w + 1.0) * 0.5 * width;
        const double ys = (1.0 - c.y / c.w) * 0.5 * height;
        if (!(std::abs(xs) < max_screen && std::abs(ys) < max_screen)) {
            ++counts.triangles_dropped;
            return false;
        }
        sx[i] = std::llround(xs * scale);
        sy[i] = std::llround(ys * scale);
    }
    // Screen y points down: counter-clockwise in NDC is a negative area here.
    const int64_t area2 = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sy[1] - sy[0]) * (sx[2] - sx[0]);
    if (area2 == 0) { ++counts.triangles_dropped; return false; }
    if (area2 > 0 && o.cull_backfaces) { ++counts.triangles_culled; return false; }
    if (area2 < 0) std::swap(order[1], order[2]);  // make the area positive

    int64_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) { X[i] = sx[order[i]]; Y[i] = sy[order[i]]; }
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;  // edge j -> k, opposite vertex i
        const int64_t dx = X[k] - X[j], dy = Y[k] - Y[j];
        const int64_t a = -dy, b = dx, c = dy * X[j] - dx * Y[j];
        s.owns[i] = dy < 0 || (dy == 0 && dx > 0);
        s.least_e[i] = s.owns[i] ? 0 : 1;
        s.step_x[i] = a * (int64_t{1} << o.subpixel_bits);
        s.step_y[i] = b * (int64_t{1} << o.subpixel_bits);
        s.rise_x[i] = std::max<int64_t>(0, s.step_x[i]);
        s.rise_y[i] = std::max<int64_t>(0, s.step_y[i]);
        const int64_t half = int64_t{1} << (o.subpixel_bits - 1);
        s.e_origin[i] = a * half + b * half + c;
    }
    s.inv_area2 = 1.0 / static_cast<double>(area2 < 0 ? -area2 : area2);
    for (int i = 0; i < 3; ++i) {
        const scene_vertex& v = *corner[order[i]];
        s.inv_w[i] = 1.0 / v.clip.w;
        s.depth[i] = (v.clip.z / v.clip.w + 1.0) * 0.5;
    }
    s.object = object;

    auto lo = [&](const int64_t* p) { return std::min({p[0], p[1], p[2]}) >> o.subpixel_bits; };
    auto hi = [&](const int64_t* p) { return std::max({p[0], p[1], p[2]}) >> o.subpixel_bits; };
    s.x0 = static_cast<int>(std::max<int64_t>(0, lo(X)));
    s.y0 = static_cast<int>(std::max<int64_t>(0, lo(Y)));
    s.x1 = static_cast<int>(std::min<int64_t>(width - 1, hi(X)));
    s.y1 = static_cast<int>(std::min<int64_t>(height - 1, hi(Y)));
    return s.x0 <= s.x1 && s.y0 <= s.y1;
}

// Set up what the fragments of a triangle interpolate, its corners in `order`; its vectors are
// appended to `vectors`.
raster_core::triangle_attributes set_up_attributes(const scene_data& scene, const corners& corner, int object,
                                                   const raster_options& o, const int (&order)[3],
                                                   std::vector<double>& channels) {
    using attributes = raster_core::triangle_attributes;
    attributes s;
    double twist_in[3], twist[3] = {};
    bool pole[3];
    for (int i = 0; i < 3; ++i) {
        const scene_vertex& v = *corner[order[i]];
        twist_in[i] = v.twist;
        s.position[i] = v.position;
        s.tangent[i] = v.tangent;
        pole[i] = on_pole(to_polar(v.normal));
    }
    s.light_count = scene.light_count;
    s.specular = specular_enabled(scene.objects[object].phong);
    const scene_object& obj = scene.objects[object];
    s.needs_twist = o.every_field || obj.bump_map >= 0;
    s.needs_uv = s.needs_twist || obj.color_texture >= 0;
    const size_t vectors = 1 + static_cast<size_t>(s.light_count) * (s.specular ? 2 : 1);
    const size_t stride = attributes::first_vector + vectors * channels_per_vector(o.interpolation);
    s.first_channel = static_cast<uint32_t>(channels.size());
    s.channel_count = static_cast<uint32_t>(stride);
    channels.resize(channels.size() + 3 * stride);
    double* const out = channels.data() + s.first_channel;
    set_twist(twist_in, pole, twist);
    for (int i = 0; i < 3; ++i) {
        const scene_vertex& v = *corner[order[i]];
        out[i * stride + attributes::u] = v.uv.x;
        out[i * stride + attributes::v] = v.uv.y;
        out[i * stride + attributes::twist] = twist[i];
    }
    // N, then L of every light, then H of every light
    size_t at = attributes::first_vector;
    const auto add_vector = [&](auto&& of_corner) {
        const glm::dvec3 v[3] = {of_corner(*corner[order[0]]), of_corner(*corner[order[1]]), of_corner(*corner[order[2]])};
        set_vector_channels(v, o.interpolation, out + at, stride);
        at += channels_per_vector(o.interpolation);
    };
    add_vector([](const scene_vertex& v) { return v.normal; });
    for (int pass = 0; pass < (s.specular ? 2 : 1); ++pass)
        for (int k = 0; k < s.light_count; ++k)
            add_vector([&](const scene_vertex& v) { return pass == 0 ? v.light[k] : v.half[k]; });
    s.has_tangents = glm::dot(s.tangent[0], s.tangent[0]) > 0.0 && glm::dot(s.tangent[1], s.tangent[1]) > 0.0 &&
                     glm::dot(s.tangent[2], s.tangent[2]) > 0.0;
    s.handedness = corner[0]->handedness < 0.0 ? -1 : 1;
    return s;
}

// v / |v|, or `fallback` for a vector too short to have a direction.
glm::dvec3 unit_or(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double len = glm::length(v);
    return len > 1e-300 ? v / len : fallback;
}

// The signed distance of a clip-space point from the near plane (z = -w): >= 0 is in front.
double near_distance(const glm::dvec4& c) { return c.z + c.w; }

// The point where edge a -> b meets the near plane, every attribute interpolated linearly in clip
// space (which is what perspective-correct interpolation is along the edge); unit vectors
// renormalised, the twist along the shortest arc (unknown when either end's is).
scene_vertex near_crossing(const scene_vertex& a, const scene_vertex& b) {
    const double t = near_distance(a.clip) / (near_distance(a.clip) - near_distance(b.clip));
    const auto lerp = [t](const auto& x, const auto& y) { return x + (y - x) * t; };
    const auto unit = [&](const glm::dvec3& x, const glm::dvec3& y) { return unit_or(lerp(x, y), x); };
    scene_vertex v = a;
    v.clip = lerp(a.clip, b.clip);
    v.clip.z = -v.clip.w;  // on the plane exactly
    v.uv = lerp(a.uv, b.uv);
    v.normal = unit(a.normal, b.normal);
    for (int k = 0; k < max_lights; ++k) {
        v.light[k] = unit(a.light[k], b.light[k]);
        v.half[k] = unit(a.half[k], b.half[k]);
    }
    v.twist = a.twist + t * wrap_signed_radians(b.twist - a.twist);  // NaN stays NaN
    v.position = lerp(a.position, b.position);
    v.tangent = lerp(a.tangent, b.tangent);
    return v;
}

// Near-plane clipping (Sutherland-Hodgman against one plane): the part of the triangle in
// front of the near plane as 0, 1 or 2 triangles (a fan), so that a camera inside a scene loses
// no geometry. A triangle wholly in front is passed on as it is.
int clip_to_near(const corners& in, std::array<scene_vertex, 4>& made, std::array<corners, 2>& out) {
    bool all_in = true;
    for (const scene_vertex* v : in) all_in = all_in && near_distance(v->clip) >= 0.0;
    if (all_in) {
        out[0] = in;
        return 1;
    }
    std::array<const scene_vertex*, 4> polygon{};
    int n = 0, m = 0;
    for (int i = 0; i < 3; ++i) {
        const scene_vertex& a = *in[i];
        const scene_vertex& b = *in[(i + 1) % 3];
        const bool a_in = near_distance(a.clip) >= 0.0, b_in = near_distance(b.clip) >= 0.0;
        if (a_in) polygon[n++] = &a;
        if (a_in != b_in) {
            made[m] = near_crossing(a_in ? a : b, a_in ? b : a);
            polygon[n++] = &made[m++];
        }
    }
    int triangles = 0;
    for (int i = 1; i + 1 < n; ++i) out[triangles++] = {polygon[0], polygon[i], polygon[i + 1]};
    return triangles;
}

// d in [0, 1] (the callers test it): the scaled value is then >= 0.5, so truncation is its floor.
uint32_t quantize_depth(double d) {
    return static_cast<uint32_t>(static_cast<int64_t>(d * 4294967295.0 + 0.5));
}

}  // namespace

namespace {
bool covers_a_sample(const setup& s);
}  // namespace

raster_core::raster_core(const scene_data& scene, const raster_options& options)
    : options_(options), width_(scene.width), height_(scene.height), lights_(scene.lights),
      viewer_(scene.viewer) {
    if (scene.light_count < 1 || scene.light_count > max_lights)
        throw model_bug("raster_core: light_count out of [1, max_lights]");
    if (width_ < 1 || height_ < 1 || options.block_width < 1 ||
        options.block_height < 1 || options.subpixel_bits < 1 || options.subpixel_bits > 8)
        throw model_bug("raster_core: bad options");
    blocks_x_ = (width_ + options.block_width - 1) / options.block_width;
    blocks_y_ = (height_ + options.block_height - 1) / options.block_height;
    keep_blocks(options.kept_blocks);

    counts_.triangles = scene.triangles.size();
    setups_.reserve(scene.triangles.size());
    for (const scene_triangle& t : scene.triangles) {
        const corners in{&scene.vertices[t.v[0]], &scene.vertices[t.v[1]], &scene.vertices[t.v[2]]};
        std::array<scene_vertex, 4> made;
        std::array<corners, 2> parts;
        const int n = clip_to_near(in, made, parts);
        if (n == 0) ++counts_.triangles_dropped;  // wholly behind the near plane
        for (int i = 0; i < n; ++i) {
            setup s;
            int order[3];
            if (!set_up(scene, parts[i], t.object, options, s, order, counts_)) continue;
            if (covers_a_sample(s)) {
                s.attributes = static_cast<uint32_t>(attributes_.size());
                attributes_.push_back(set_up_attributes(scene, parts[i], t.object, options, order, channels_));
            }
            setups_.push_back(s);
        }
    }
    // Bin the triangles to the blocks their bounding boxes touch (two passes: count, fill).
    bin_start_.assign(block_count() + 1, 0);
    auto for_each_block = [&](const setup& s, auto&& f) {
        for (int by = s.y0 / options.block_height; by <= s.y1 / options.block_height; ++by)
            for (int bx = s.x0 / options.block_width; bx <= s.x1 / options.block_width; ++bx)
                f(by * blocks_x_ + bx);
    };
    for (const setup& s : setups_) for_each_block(s, [&](int b) { ++bin_start_[b + 1]; });
    for (int b = 0; b < block_count(); ++b) bin_start_[b + 1] += bin_start_[b];
    bins_.resize(bin_start_.back());
    std::vector<uint32_t> fill(bin_start_.begin(), bin_start_.end() - 1);
    for (uint32_t t = 0; t < setups_.size(); ++t)
        for_each_block(setups_[t], [&](int b) { bins_[fill[b]++] = t; });
    winner_.resize(static_cast<size_t>(options.block_width) * options.block_height);
}

raster_core::~raster_core() = default;
raster_core::raster_core(raster_core&&) = default;

void raster_core::keep_blocks(std::shared_ptr<const std::vector<bool>> kept) {
    if (kept && kept->size() != static_cast<size_t>(block_count()))
        throw model_bug("raster_core: kept_blocks has " + std::to_string(kept->size()) + " flags for " +
                        std::to_string(block_count()) + " blocks");
    options_.kept_blocks = std::move(kept);
}

size_t raster_core::triangles_set_up() const { return setups_.size(); }
size_t raster_core::triangles_with_attributes() const { return attributes_.size(); }

raster_block raster_core::block(int index) const {
    raster_block b;
    b.x0 = (index % blocks_x_) * options_.block_width;
    b.y0 = (index / blocks_x_) * options_.block_height;
    b.width = std::min(options_.block_width, width_ - b.x0);
    b.height = std::min(options_.block_height, height_ - b.y0);
    return b;
}

void raster_core::form_vectors(const triangle_attributes& s, const double (&p)[3], fragment& f) const {
    const glm::dvec3 position = p[0] * s.position[0] + p[1] * s.position[1] + p[2] * s.position[2];
    const glm::dvec3 n = to_cartesian(f.n);
    const glm::dvec3 to_eye = viewer_.infinite ? viewer_.direction : unit_or(viewer_.eye - position, n);
    for (int k = 0; k < s.light_count; ++k) {
        const light_source& light = lights_[k];
        const glm::dvec3 l = light.point ? unit_or(light.vector - position, n) : light.vector;
        f.l[k] = to_polar(l);
        if (s.specular) f.h[k] = to_polar(unit_or(l + to_eye, n));
    }
    if (s.has_tangents && s.needs_twist) {
        // The interpolated tangent projected on the plane of the fragment's N, against N's e_theta.
        const glm::dvec3 t = p[0] * s.tangent[0] + p[1] * s.tangent[1] + p[2] * s.tangent[2];
        f.twist = twist_angle(n, t);
    }
}

block_result raster_core::process_block(int index, uint32_t* depth, std::vector<fragment>& out) {
    return process_block(index, depth, out, winner_, counts_);
}

namespace {

// The edge functions of triangle s at the centre of pixel (x, y): a X + b Y + c at X = x 2^bits +
// half, Y = y 2^bits + half, the same integers from the centre of pixel (0, 0).
void edges_at(const setup& s, int x, int y, int64_t (&e)[3]) {
    for (int i = 0; i < 3; ++i) e[i] = s.e_origin[i] + s.step_x[i] * x + s.step_y[i] * y;
}

// Whether a sample with edge functions e is inside triangle s (top-left rule).
bool covers(const setup& s, const int64_t (&e)[3]) {
    return (e[0] >= s.least_e[0]) & (e[1] >= s.least_e[1]) & (e[2] >= s.least_e[2]);
}

// Whether a sample of the pixel rectangle with corner edge values e (at its first pixel) and
// `columns` x `rows` steps beyond it may be inside triangle s: false when some edge function is
// below its bound at every corner (each is affine, so its greatest value is at a corner).
bool may_cover(const setup& s, const int64_t (&e)[3], int columns, int rows) {
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
        const int64_t greatest = e[i] + s.rise_x[i] * columns + s.rise_y[i] * rows;
        inside &= greatest >= s.least_e[i];
    }
    return inside;
}

// Whether triangle s covers a sample of its bounding box. Tested sample by sample (as the depth
// pass does) only where the box is small; a larger triangle is taken to cover one.
bool covers_a_sample(const setup& s) {
    constexpr int64_t tested_pixels = 64;
    if (int64_t{s.x1 - s.x0 + 1} * (s.y1 - s.y0 + 1) > tested_pixels) return true;
    for (int y = s.y0; y <= s.y1; ++y)
        for (int x = s.x0; x <= s.x1; ++x) {
            int64_t e[3];
            edges_at(s, x, y, e);
            if (covers(s, e)) return true;
        }
    return false;
}

// The hierarchical depth test. floor(n / d) and ceil(n / d) for d > 0.
int64_t floor_div(int64_t n, int64_t d) { return n / d - ((n % d != 0) && (n < 0) ? 1 : 0); }
int64_t ceil_div(int64_t n, int64_t d) { return -floor_div(-n, d); }

// The samples of triangle s on pixel row y between xa and xb, the same as covers() would find,
// from the edge functions (no per-sample work): the pixels [lo, hi] (none when lo > hi). On row
// y edge i is A x + K with A = its step in x and K its value at (0, y), and a sample is in when
// A x + K >= (owns_i ? 0 : 1).
void covered_span(const setup& s, int xa, int xb, int y, int64_t& lo, int64_t& hi) {
    lo = xa, hi = xb;
    for (int i = 0; i < 3 && lo <= hi; ++i) {
        const int64_t A = s.step_x[i], K = s.e_origin[i] + s.step_y[i] * y;
        const int64_t need = (s.owns[i] ? 0 : 1) - K;  // A x >= need
        if (A > 0)
            lo = std::max(lo, ceil_div(need, A));
        else if (A < 0)
            hi = std::min(hi, floor_div(-need, -A));
        else if (need > 0)
            hi = lo - 1;
    }
}

// The samples of triangle s in the pixel rectangle [xa, xb] x [ya, yb], counted row by row.
uint64_t covered_samples(const setup& s, int xa, int xb, int ya, int yb) {
    uint64_t n = 0;
    for (int y = ya; y <= yb; ++y) {
        int64_t lo, hi;
        covered_span(s, xa, xb, y, lo, hi);
        if (lo <= hi) n += static_cast<uint64_t>(hi - lo + 1);
    }
    return n;
}

// A lower bound of the depth depth_pass computes at every sample of triangle s in the pixel
// rectangle [xa, xb] x [ya, yb]: the depth is affine in the sample position, so it is least at a
// corner of the rectangle, and never less than the least vertex depth; each bound is lowered by
// more than the rounding of the double arithmetic can move it (about 1e-15 of the terms' size).
double least_depth(const setup& s, int xa, int xb, int ya, int yb) {
    constexpr double rounding = 1e-13;
    const double size = 1.0 + std::max({std::abs(s.depth[0]), std::abs(s.depth[1]), std::abs(s.depth[2])});
    const double vertices = std::min({s.depth[0], s.depth[1], s.depth[2]}) - rounding * size;
    double corners = std::numeric_limits<double>::infinity();
    for (const int x : {xa, xb})
        for (const int y : {ya, yb}) {
            int64_t e[3];
            edges_at(s, x, y, e);
            double w[3];
            s.screen_weights(e, w);
            const double d = s.depth_at(w);
            const double terms = std::abs(w[0] * s.depth[0]) + std::abs(w[1] * s.depth[1]) + std::abs(w[2] * s.depth[2]);
            corners = std::min(corners, d - rounding * (size + terms));
        }
    return std::max(vertices, corners);
}

// Whether no sample of s in the rectangle can pass the depth test against words <= `greatest`.
bool wholly_behind(const setup& s, int xa, int xb, int ya, int yb, uint32_t greatest) {
    const double d = least_depth(s, xa, xb, ya, yb);
    if (!(d >= 0.0)) return false;  // in front of the near plane's depth, or NaN: test every sample
    return quantize_depth(std::min(d, 1.0)) >= greatest;
}

uint32_t greatest_word(const uint32_t* depth, size_t n) { return *std::max_element(depth, depth + n); }

}  // namespace

block_result raster_core::depth_pass(int index, uint32_t* depth, std::vector<int32_t>& winner,
                                     raster_counts& counts) const {
    return depth_pass(block(index), index, depth, winner, counts);
}

// Inline in process_block: one call per block (2 x 2 pixels by default) less.
[[gnu::always_inline]] inline block_result raster_core::depth_pass(const raster_block& blk, int index, uint32_t* depth,
                                                                  std::vector<int32_t>& winner,
                                                                  raster_counts& counts) const {
    const size_t words = static_cast<size_t>(blk.width) * blk.height;
    winner.resize(words);  // no reallocation once the scratch has held a whole block
    std::fill(winner.begin(), winner.end(), -1);
    block_result r;
    // The hierarchical depth test: the block's greatest depth word, kept up to date as the
    // triangles are tested (hardware keeps it beside the depth buffer).
    const bool hierarchical = options_.hierarchical_depth;
    uint32_t greatest = hierarchical ? greatest_word(depth, words) : depth_clear;
    for (uint32_t k = bin_start_[index]; k < bin_start_[index + 1]; ++k) {
        const setup& s = setups_[bins_[k]];
        const int xa = std::max(s.x0, blk.x0), xb = std::min(s.x1, blk.x0 + blk.width - 1);
        const int ya = std::max(s.y0, blk.y0), yb = std::min(s.y1, blk.y0 + blk.height - 1);
        if (hierarchical && wholly_behind(s, xa, xb, ya, yb, greatest)) {
            ++counts.tiles_culled;
            counts.fragments_culled += covered_samples(s, xa, xb, ya, yb);
            continue;
        }
        const uint32_t updates_before = r.depth_updates;
        int64_t e_row[3];  // the edge functions at (xa, y), stepped in y and then in x (exact integers)
        edges_at(s, xa, ya, e_row);
        if (!may_cover(s, e_row, xb - xa, yb - ya)) continue;  // no sample covered: nothing to test
        const int32_t triangle = static_cast<int32_t>(bins_[k]);
        for (int y = ya; y <= yb; ++y) {
            int64_t e_step[3] = {e_row[0], e_row[1], e_row[2]};
            for (int j = 0; j < 3; ++j) e_row[j] += s.step_y[j];
            // the block words of the row's pixels xa .. xb
            uint32_t* const depth_row = depth + ((y - blk.y0) * blk.width + (xa - blk.x0));
            int32_t* const winner_row = winner.data() + (depth_row - depth);
            for (int i = 0; i <= xb - xa; ++i) {
                const int64_t e[3] = {e_step[0], e_step[1], e_step[2]};
                for (int j = 0; j < 3; ++j) e_step[j] += s.step_x[j];
                if (!covers(s, e)) continue;
                double w[3];
                s.screen_weights(e, w);
                const double d = s.depth_at(w);
                if (!(d >= 0.0 && d <= 1.0)) { ++counts.depth_clipped; continue; }
                ++r.depth_tests;
                const uint32_t q = quantize_depth(d);
                if (q < depth_row[i]) {
                    depth_row[i] = q;
                    winner_row[i] = triangle;
                    ++r.depth_updates;
                }
            }
        }
        if (hierarchical && r.depth_updates != updates_before) greatest = greatest_word(depth, words);
    }
    return r;
}

raster_core::frame_coverage raster_core::coverage() const {
    if (options_.hierarchical_depth) throw model_bug("raster_core::coverage: not with the hierarchical depth test");
    const size_t row_words = (static_cast<size_t>(width_) + 63) / 64;
    std::vector<uint64_t> visible(row_words * static_cast<size_t>(height_), 0);  // one bit per pixel
    const auto mark = [&](int y, int64_t x) {
        visible[static_cast<size_t>(y) * row_words + static_cast<size_t>(x / 64)] |= uint64_t{1} << (x % 64);
    };
    frame_coverage c;
    c.depth_tests.assign(static_cast<size_t>(height_), 0);
    for (const setup& s : setups_) {
        constexpr double deepest_passing = 1.0 - 1e-9;  // well below depth_clear's 1 - 1.2e-10
        bool passes_all = true;
        for (const double d : s.depth) passes_all = passes_all && d >= 0.0 && d <= deepest_passing;
        for (int y = s.y0; y <= s.y1; ++y) {
            int64_t lo, hi;
            covered_span(s, s.x0, s.x1, y, lo, hi);
            if (passes_all && lo <= hi) c.depth_tests[static_cast<size_t>(y)] += static_cast<uint32_t>(hi - lo + 1);
            for (int64_t x = lo; x <= hi; ++x) {
                if (!passes_all) {  // as depth_pass tests the sample
                    int64_t e[3];
                    edges_at(s, static_cast<int>(x), y, e);
                    double w[3];
                    s.screen_weights(e, w);
                    const double d = s.depth_at(w);
                    if (!(d >= 0.0 && d <= 1.0)) continue;
                    ++c.depth_tests[static_cast<size_t>(y)];
                    if (quantize_depth(d) == depth_clear) continue;
                }
                mark(y, x);
            }
        }
    }
    c.visible.assign(static_cast<size_t>(height_), 0);
    c.block_visible.assign(static_cast<size_t>(block_count()), 0);
    for (int y = 0; y < height_; ++y)
        for (size_t k = 0; k < row_words; ++k)
            for (uint64_t bits = visible[static_cast<size_t>(y) * row_words + k]; bits != 0; bits &= bits - 1) {
                const int x = static_cast<int>(k * 64) + __builtin_ctzll(bits);
                ++c.visible[static_cast<size_t>(y)];
                c.block_visible[static_cast<size_t>((y / options_.block_height) * blocks_x_ + x / options_.block_width)] = 1;
            }
    return c;
}

template <interpolation_mode mode>
void raster_core::emit_fragments(const raster_block& blk, const uint32_t* depth, const std::vector<int32_t>& winner,
                                 std::vector<fragment>& out, block_result& r, raster_counts& counts) const {
    using attributes = triangle_attributes;
    constexpr size_t per_vector = channels_per_vector(mode);
    const bool per_fragment_vectors = options_.per_fragment_vectors;
    const int32_t* const won = winner.data();
    for (int row = 0, i = 0; row < blk.height; ++row)
        for (int column = 0; column < blk.width; ++column, ++i) {
            if (won[i] < 0) continue;
            const int x = blk.x0 + column, y = blk.y0 + row;
            const setup& g = setups_[won[i]];
            if (g.attributes == no_attributes) throw model_bug("raster_core: a triangle covering no sample won one");
            const attributes& s = attributes_[g.attributes];
            int64_t e[3];
            edges_at(g, x, y, e);
            double w[3];
            g.screen_weights(e, w);
            double p[3];
            for (int j = 0; j < 3; ++j) p[j] = w[j] * g.inv_w[j];
            const double norm = 1.0 / (p[0] + p[1] + p[2]);
            for (double& pj : p) pj *= norm;
            // every channel at once: p0 c0 + p1 c1 + p2 c2, in that order
            const size_t n = s.channel_count;
            const double* const c0 = channels_.data() + s.first_channel;
            const double* const c1 = c0 + n;
            const double* const c2 = c1 + n;
            double value[attributes::max_channels];
            for (size_t c = 0; c < n; ++c) value[c] = p[0] * c0[c] + p[1] * c1[c] + p[2] * c2[c];

            fragment& f = out.emplace_back();  // built in place: no copy of the record
            f.x = static_cast<uint16_t>(x);
            f.y = static_cast<uint16_t>(y);
            f.depth = depth[i];
            f.object = g.object;
            if (s.needs_uv) {
                f.u = value[attributes::u];
                f.v = value[attributes::v];
            }
            const double* const vectors = value + attributes::first_vector;
            f.n = vector_of_channels<mode>(vectors);
            f.light_count = static_cast<uint8_t>(s.light_count);
            f.specular = s.specular;
            if (s.needs_twist) f.twist = wrap_phi(value[attributes::twist]);
            if (per_fragment_vectors)
                form_vectors(s, p, f);
            else
                for (int k = 0; k < s.light_count; ++k) {
                    f.l[k] = vector_of_channels<mode>(vectors + per_vector * (1 + k));
                    if (s.specular) f.h[k] = vector_of_channels<mode>(vectors + per_vector * (1 + s.light_count + k));
                }
            counts.l_interpolations += s.light_count;
            if (s.specular) counts.h_interpolations += s.light_count;
            f.handedness = s.handedness;
            ++r.shaded;
        }
}

block_result raster_core::process_block(int index, uint32_t* depth, std::vector<fragment>& out,
                                        std::vector<int32_t>& winner, raster_counts& counts) const {
    const raster_block blk = block(index);
    // Pass 1: depth test every binned triangle over the block.
    block_result r = depth_pass(blk, index, depth, winner, counts);
    // Pass 2: the visible fragments, perspective-correct.
    if (options_.interpolation == interpolation_mode::angular)
        emit_fragments<interpolation_mode::angular>(blk, depth, winner, out, r, counts);
    else
        emit_fragments<interpolation_mode::cartesian>(blk, depth, winner, out, r, counts);
    counts.depth_tests += r.depth_tests;
    counts.depth_updates += r.depth_updates;
    counts.fragments_shaded += r.shaded;
    return r;
}

}  // namespace bumpsim
