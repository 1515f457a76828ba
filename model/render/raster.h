// The rasterizer's arithmetic, without SystemC: near-plane clipping, triangle set-up in fixed-point sub-pixel
// coordinates, edge functions with a top-left fill rule, a depth test before shading and
// perspective-correct interpolation of the texture coordinates, of N, of every light's L and H
// (H only for objects whose material has a specular term) and of the E7 twist angle.
//
// The screen is cut into blocks (the fragment batches: 2x2 quads, spans or square tiles). A
// block is processed whole: every triangle binned to it is depth-tested over it first, and only
// then are the visible fragments emitted, so that hidden fragments are never shaded (a
// tile-based deferred rasterizer). The depth words come from the caller, so that they can live
// in a memory model. Optionally (raster_options::hierarchical_depth) the block's greatest depth
// word is kept as the triangles are tested, and a triangle wholly behind it over the block is
// skipped (docs/pipeline.md, "Hierarchical depth test").
#pragma once

#include "model/render/fragment.h"
#include "model/render/scene_data.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace bumpsim {

enum class interpolation_mode {
    angular,    // phi and theta, phi along the shortest arc; a vertex on a pole takes its phi
                // from the other vertices (phi is undefined there)
    cartesian,  // unit vectors component-wise, then converted to angles (renormalises)
};
interpolation_mode parse_interpolation_mode(const std::string& name);  // throws user_error
const char* interpolation_mode_name(interpolation_mode m);

struct raster_options {
    int block_width = 2, block_height = 2;  // batch shape in pixels
    interpolation_mode interpolation = interpolation_mode::angular;
    // false: L and H per vertex, interpolated (the paper). true: the world position interpolated
    // perspective-correctly and L, V, H formed from it per fragment (scene_data::lights, viewer),
    // the twist from the interpolated tangent and N (the `ideal` preset, docs/pipeline.md).
    bool per_fragment_vectors = false;
    int subpixel_bits = 8;      // vertex snapping, 1..8
    bool cull_backfaces = true;
    // A hierarchical depth test (not in the paper): a triangle whose least depth over a block is
    // not less than the block's greatest depth word is skipped there without per-sample work.
    bool hierarchical_depth = false;
    // true: u, v and the twist of every fragment (a fragment record or CSV writes them). false:
    // only where a unit reads them: u and v for an object with a bump map or a color texture, the
    // twist for one with a bump map; elsewhere they stay 0 (nothing downstream changes).
    bool every_field = false;
    // A sampled frame (sim.sample, model/render/tile_sample.h): one flag per block, the blocks to
    // rasterize; the others count as blocks without triangles. Null: every block.
    std::shared_ptr<const std::vector<bool>> kept_blocks;
};

struct raster_counts {
    uint64_t triangles = 0;          // triangles in the scene
    uint64_t triangles_culled = 0;   // back faces
    uint64_t triangles_dropped = 0;  // degenerate, wholly behind the near plane, or far off-screen
    uint64_t depth_clipped = 0;      // covered samples outside the depth range [0, 1]
    uint64_t tiles_culled = 0;       // triangle-block pairs skipped by the hierarchical depth test
    uint64_t fragments_culled = 0;   // their covered samples (neither depth-tested nor clipped)
    uint64_t depth_tests = 0;        // covered samples tested (= fragments generated)
    uint64_t depth_updates = 0;      // tests passed (the depth word rewritten)
    uint64_t fragments_shaded = 0;   // visible fragments emitted
    uint64_t l_interpolations = 0;   // light vectors interpolated or formed (lights x fragments)
    uint64_t h_interpolations = 0;   // half vectors interpolated or formed (0 for objects with ks = 0)

    raster_counts& operator+=(const raster_counts& o) {
        triangles += o.triangles;
        triangles_culled += o.triangles_culled;
        triangles_dropped += o.triangles_dropped;
        depth_clipped += o.depth_clipped;
        tiles_culled += o.tiles_culled;
        fragments_culled += o.fragments_culled;
        depth_tests += o.depth_tests;
        depth_updates += o.depth_updates;
        fragments_shaded += o.fragments_shaded;
        l_interpolations += o.l_interpolations;
        h_interpolations += o.h_interpolations;
        return *this;
    }
};

struct raster_block {
    int x0 = 0, y0 = 0, width = 0, height = 0;  // clipped to the screen
};

struct block_result {
    uint32_t depth_tests = 0;
    uint32_t depth_updates = 0;
    uint32_t shaded = 0;
};

constexpr uint32_t depth_clear = 0xffffffffu;

class raster_core {
public:
    raster_core(const scene_data& scene, const raster_options& options);
    ~raster_core();
    raster_core(const raster_core&) = delete;
    raster_core& operator=(const raster_core&) = delete;
    raster_core(raster_core&&);  // handed from a sampled frame's draw to the fragment source

    // A sampled frame's blocks (raster_options::kept_blocks; null: every block), set once the
    // draw has been made on this core's depth pass, so that the scene is set up and binned once
    // (tlm/frame_sampler.h). Throws model_bug when it has not one flag per block.
    void keep_blocks(std::shared_ptr<const std::vector<bool>> kept);

    const raster_options& options() const { return options_; }
    int width() const { return width_; }
    int height() const { return height_; }
    int block_count() const { return blocks_x_ * blocks_y_; }
    raster_block block(int index) const;
    // Whether any triangle's bounding box touches the block (blocks without cost nothing).
    // In a sampled frame (raster_options::kept_blocks) a block not kept has none.
    bool block_has_triangles(int index) const {
        return bin_start_[index] != bin_start_[index + 1] &&
               (!options_.kept_blocks || (*options_.kept_blocks)[static_cast<size_t>(index)]);
    }

    // Triangles set up (binned to blocks), and of them those whose fragment attributes are set up:
    // a triangle that covers no sample (smaller than a pixel, between the samples) has none.
    size_t triangles_set_up() const;
    size_t triangles_with_attributes() const;

    // Depth-test every triangle of the block against `depth` (the block's words, row-major,
    // block.width per row; read and updated), then append its visible fragments to `out` in
    // row-major order.
    block_result process_block(int index, uint32_t* depth, std::vector<fragment>& out);
    // The same, with the caller's scratch (`winner`: one word per block pixel) and counts: the
    // core is not changed, so that threads may process different blocks at once.
    block_result process_block(int index, uint32_t* depth, std::vector<fragment>& out,
                               std::vector<int32_t>& winner, raster_counts& counts) const;

    // Pass 1 of process_block alone: the depth tests of every binned triangle over the block,
    // `winner` (one word per block pixel) the visible triangle or -1; no fragment is formed.
    // Also what a sampled frame learns of every tile beforehand (tlm/frame_sampler.h).
    block_result depth_pass(int index, uint32_t* depth, std::vector<int32_t>& winner, raster_counts& counts) const;

    // What a sampled frame learns of the whole frame before it draws (tlm/frame_sampler.h): the
    // figures of depth_pass over every block from a cleared depth buffer, without the buffer.
    // Which triangle wins a pixel is not needed: a pixel is visible when a test there passes,
    // and the first test whose word is below depth_clear does. A triangle whose vertex depths
    // are all in [0, 1 - 1e-9] passes every test it makes (its samples' depths are weighted
    // means of them), so its samples are counted span by span, row by row, with no per-sample
    // work; the others sample by sample. Not with raster_options::hierarchical_depth (which skips
    // tests by the order of depth; model_bug).
    struct frame_coverage {
        std::vector<uint32_t> depth_tests, visible;  // per pixel row: covered samples in the depth range; visible pixels
        std::vector<uint8_t> block_visible;          // per block: a pixel visible (depth_pass updates a word)
    };
    frame_coverage coverage() const;

    const raster_counts& counts() const { return counts_; }

    struct triangle_setup;       // defined in raster.cpp
    struct triangle_attributes;  // defined in raster.cpp
    static constexpr uint32_t no_attributes = 0xffffffffu;

private:
    // raster_options::per_fragment_vectors: L, H and the twist of fragment f (N set) at the
    // perspective-correct weights p.
    void form_vectors(const triangle_attributes& s, const double (&p)[3], fragment& f) const;
    // depth_pass of block `blk` (block(index)).
    block_result depth_pass(const raster_block& blk, int index, uint32_t* depth, std::vector<int32_t>& winner,
                            raster_counts& counts) const;
    // Pass 2 of process_block: the visible fragments of the block (`winner` from the depth pass).
    template <interpolation_mode mode>
    void emit_fragments(const raster_block& blk, const uint32_t* depth, const std::vector<int32_t>& winner,
                        std::vector<fragment>& out, block_result& r, raster_counts& counts) const;

    raster_options options_;
    int width_ = 0, height_ = 0;  // the scene's frame size
    std::array<light_source, max_lights> lights_{};  // for per-fragment vectors
    viewer viewer_;
    int blocks_x_ = 0, blocks_y_ = 0;
    std::vector<triangle_setup> setups_;
    std::vector<triangle_attributes> attributes_;  // of the triangles that cover a sample
    std::vector<double> channels_;  // their corners' values, u, v, the twist, N, L, H (triangle_attributes)
    std::vector<uint32_t> bin_start_;  // CSR: triangles of block b at bins_[bin_start_[b] ..)
    std::vector<uint32_t> bins_;
    std::vector<int32_t> winner_;  // per block pixel: the visible triangle, scratch
    raster_counts counts_;
};

}  // namespace bumpsim
