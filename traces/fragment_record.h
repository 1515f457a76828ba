// The rasterizer's fragment stream as a file (`bumpsim run --record-fragments FILE`), played
// back by `bumpsim replay FILE` through the later stages with another configuration, without
// rasterizing again (docs/replay.md has the format byte by byte).
//
//   header   magic "BUMPFRAG", byte-order marker, format version, the scene argument and the
//            fingerprint of the scene built from it, frame and block size, light and object
//            counts, the frame's block count, the full effective configuration (TOML)
//   blocks   every block with triangles, in order: index, depth tests, depth updates,
//            fragment count, then the fragments' rasterizer fields
//   trailer  an end mark, the raster counts (model/render/raster.h), blocks and fragments written,
//            and an FNV-1a 64 checksum of every byte before it
//
// Values are in the writer's byte order (the marker rejects a file from the other one); reals
// are the IEEE doubles themselves, so a replay sees exactly the fragments the run had.
#pragma once

#include "model/render/fragment_source.h"
#include "model/render/scene_data.h"
#include "testbench/config/atomic_file.h"

#include <cstdint>
#include <ios>
#include <memory>
#include <string>
#include <vector>

namespace bumpsim {

constexpr uint32_t fragment_record_version = 1;

struct fragment_record_header {
    std::string scene;          // the --scene argument (a built-in name or a scene file)
    uint64_t scene_hash = 0;    // scene_fingerprint() of the scene rendered
    uint32_t width = 0, height = 0;              // frame, pixels
    uint32_t block_width = 0, block_height = 0;  // batch shape, pixels
    uint32_t light_count = 1;
    uint32_t object_count = 0;
    uint32_t block_count = 0;   // blocks in the frame (with and without triangles)
    std::string configuration;  // parameters::to_toml() of the run
};

// Everything of a scene that the fragments or the later stages' inputs depend on: frame size,
// lights, geometry with every per-vertex vector, objects (maps, color, whether the material
// has a specular term) and the maps' contents. The material coefficients themselves are left
// out: a replay may change them (they only reach the illumination unit's tables).
uint64_t scene_fingerprint(const scene_data& scene);

class fragment_record_writer {
public:
    // Opens FILE's temporary file; user_error naming `path` when that fails.
    fragment_record_writer(const std::string& path, const fragment_record_header& header);
    void write_block(int index, const block_result& r, const fragment* fragments, size_t count);
    // The trailer, then FILE appears (atomic_file.h); without commit() nothing is left.
    void commit(const raster_counts& counts);
    uint64_t bytes_written() const { return bytes_; }
    const std::string& path() const { return file_.path(); }

private:
    void put(const std::string& bytes);

    atomic_output_file file_;
    uint32_t light_count_;
    uint64_t checksum_, bytes_ = 0, blocks_ = 0, fragments_ = 0;
    std::string buffer_;
};

// A fragment source that also writes what it passes on (bumpsim run --record-fragments).
class recording_source : public fragment_source {
public:
    recording_source(std::unique_ptr<fragment_source> inner, fragment_record_writer& writer)
        : inner_(std::move(inner)), writer_(writer) {}
    bool next_block(int& index, raster_block& region) override { return inner_->next_block(index, region); }
    block_result process_block(int index, uint32_t* depth, std::vector<fragment>& out) override;
    const raster_counts& counts() const override { return inner_->counts(); }
    bool shades_ahead() const override { return inner_->shades_ahead(); }

private:
    std::unique_ptr<fragment_source> inner_;
    fragment_record_writer& writer_;
};

// A recorded stream as the rasterizer's fragment source (bumpsim replay). The constructor
// reads the whole file once and checks it (magic, byte order, version, structure, counts,
// checksum): a user_error naming the file for a truncated, corrupted, foreign or
// wrong-version one. Then the blocks are read again one by one as the rasterizer asks.
// process_block writes each visible fragment's depth into the block's words, which is what the
// depth test left there: the depth buffer ends as in the recorded run.
class record_file_reader;  // fragment_record.cpp

class recorded_source : public fragment_source {
public:
    explicit recorded_source(const std::string& path);
    ~recorded_source() override;
    const fragment_record_header& header() const { return header_; }
    // The record against the scene a replay rebuilt from it (`path`: the record's name for the
    // message): frame size, object and light counts, every fragment's specular flag against its
    // object's material. user_error when they disagree; before anything is simulated.
    void check_scene(const scene_data& scene, const std::string& path) const;
    uint64_t fragment_count() const { return fragments_; }

    bool next_block(int& index, raster_block& region) override;
    block_result process_block(int index, uint32_t* depth, std::vector<fragment>& out) override;
    const raster_counts& counts() const override { return counts_; }

private:
    std::unique_ptr<record_file_reader> reader_;
    std::streamoff body_ = 0;  // where the first block starts
    fragment_record_header header_;
    raster_counts counts_;     // from the trailer
    uint64_t fragments_ = 0;
    int pending_ = -1;         // the block whose head next_block read
    static constexpr uint8_t seen_diffuse_only = 1, seen_specular = 2;
    std::vector<uint8_t> object_flags_;  // per object: which kinds of fragment the record has
    block_result pending_result_;
};

}  // namespace bumpsim
