// The pipeline's statistics tree: every figure of report.json but host.* and the configuration.
#include "tlm/pipeline.h"

#include <string>

namespace bumpsim {

void pipeline::register_stats(const pipeline_config& config) {
    const raster_counts* rc = &raster.counts();
    const double mhz = config.clock_mhz;

    stat_group& frame = stats_.group("frame");
    frame.add("width", stat_unit::pixels, "frame width", [this] { return width_; });
    frame.add("height", stat_unit::pixels, "frame height", [this] { return height_; });
    frame.add("cycles", stat_unit::cycles, "cycles until the last pixel and depth write of the frame completed",
              [this] { return frame_cycles(); });
    frame.add("sim_time_ns", stat_unit::ns, "frame.cycles at the configured clock",
              [this, mhz] { return frame_cycles() * 1e3 / mhz; });
    frame.add("clock_mhz", stat_unit::mhz, "the configured clock", [mhz] { return mhz; });

    stat_group& tri = stats_.group("triangles");
    tri.add("total", stat_unit::triangles, "triangles in the scene", &rc->triangles);
    tri.add("culled", stat_unit::triangles, "back faces culled", &rc->triangles_culled);
    tri.add("dropped", stat_unit::triangles, "degenerate triangles, or wholly behind the near plane or far off-screen",
            &rc->triangles_dropped);

    stat_group& frag = stats_.group("fragments");
    frag.add("generated", stat_unit::fragments, "covered samples inside the depth range: each costs one depth test",
             &rc->depth_tests);
    frag.add("shaded", stat_unit::fragments, "visible fragments, shaded once each (hidden ones never are)",
             &rc->fragments_shaded);
    frag.add("occluded", stat_unit::fragments, "generated - shaded: fragments that cost only their depth test",
             [rc] { return rc->depth_tests - rc->fragments_shaded; });
    frag.add("depth_updates", stat_unit::fragments, "depth tests passed", &rc->depth_updates);
    frag.add("depth_clipped", stat_unit::fragments, "covered samples outside the depth range [0, 1] (not tested)",
             &rc->depth_clipped);
    frag.add("l_interpolated", stat_unit::vectors, "light vectors interpolated (lights x shaded fragments)",
             &rc->l_interpolations);
    frag.add("h_interpolated", stat_unit::vectors,
             "half vectors interpolated (lights x shaded fragments of materials with ks != 0)", &rc->h_interpolations);
    frag.add("bump_fetched", stat_unit::fragments, "fragments whose N' was read from a bump map",
             [this] { return bvf.bump_samples(); });

    stat_group& thr = stats_.group("throughput");
    const auto cycles_real = [this] { return static_cast<double>(frame_cycles()); };
    thr.add("fragments_per_cycle", stat_unit::fragments_per_cycle, "fragments.shaded / frame.cycles",
            [rc, cycles_real] { return ratio(static_cast<double>(rc->fragments_shaded), cycles_real()); });
    thr.add("mfragments_per_second", stat_unit::mfragments_per_second,
            "shaded fragments per simulated second, at the configured clock",
            [rc, mhz, cycles_real] { return ratio(rc->fragments_shaded * mhz, cycles_real()); });

    stat_group& tables = stats_.group("tables");
    for (int t = 0; t < table_count; ++t) {
        const table_id id = static_cast<table_id>(t);
        tables.group(table_name(id)).add("accesses", stat_unit::reads,
            std::string("reads of the ") + table_name(id) + " ROM (VRU and IU together)",
            [this, t] { return ops().table_reads[t]; });
    }

    stat_group& ops_group = stats_.group("ops");
    auto add_ops = [](stat_group& g, std::function<op_counts()> get, const std::string& who) {
        g.add("multiplies", stat_unit::operations, "multiplications, " + who, [get] { return get().multiplies; });
        g.add("adds", stat_unit::operations, "additions and subtractions, " + who, [get] { return get().adds; });
        g.add("divides", stat_unit::operations, "divisions, " + who, [get] { return get().divides; });
        g.add("square_roots", stat_unit::operations, "square roots, " + who, [get] { return get().square_roots; });
        g.add("table_accesses", stat_unit::reads, "ROM table reads, " + who, [get] { return get().table_accesses(); });
    };
    add_ops(ops_group, [this] { return ops(); }, "VRU and IU");
    add_ops(ops_group.group("vru"), [this] { return vru.algorithm().counts(); }, "vector rotation unit");
    add_ops(ops_group.group("iu"), [this] { return iu.algorithms().counts(); }, "illumination unit");

    register_component_stats(stats_.group(memory_group), component_kind::memory);
    std::vector<const bumpsim::memory*> memories;
    for (const component& c : components_)
        if (auto* m = dynamic_cast<const bumpsim::memory*>(c.module)) memories.push_back(m);
    auto total_bytes = [memories] {
        uint64_t b = 0;
        for (const bumpsim::memory* m : memories) b += m->bytes_read() + m->bytes_written();
        return b;
    };
    stat_group& bw = stats_.group("bandwidth");
    const auto shaded = [rc] { return static_cast<double>(rc->fragments_shaded); };
    bw.add("total_bytes", stat_unit::bytes, "bytes read and written, every memory", total_bytes);
    bw.add("bytes_per_fragment", stat_unit::bytes_per_fragment, "bandwidth.total_bytes / fragments.shaded",
           [total_bytes, shaded] { return ratio(static_cast<double>(total_bytes()), shaded()); });
    bw.add("bvf_bytes_per_fragment", stat_unit::bytes_per_fragment, "memory.bvf.bytes_read / fragments.shaded",
           [this, shaded] { return ratio(static_cast<double>(memory.bvf.bytes_read()), shaded()); });
    bw.add("gbytes_per_second", stat_unit::gbytes_per_second,
           "bandwidth.total_bytes / frame.sim_time_ns (1 GB = 1e9 bytes)",
           [total_bytes, mhz, cycles_real] { return ratio(total_bytes() * mhz * 1e-3, cycles_real()); });

    register_component_stats(stats_.group(unit_group), component_kind::unit);

    stat_group& cache = stats_.group("cache");
    // Each stream's cache is named after the memory it reads (bvf.mem and bvf.tex_mem, bound in
    // tlm/pipeline.cpp).
    const texel_stream* streams[] = {&bvf.bump_stream(), &bvf.color_stream()};
    const char* stream_names[] = {memory.bvf.basename(), memory.texture.basename()};
    auto sum = [streams](bool hits) {
        uint64_t s = 0;
        for (const texel_stream* t : streams)
            if (t->cache()) s += hits ? t->cache()->hits() : t->cache()->misses();
        return s;
    };
    cache.add("hits", stat_unit::lookups, "texel cache hits, both streams (0 without a cache)", [sum] { return sum(true); });
    cache.add("misses", stat_unit::lookups, "texel cache misses (line fills), both streams", [sum] { return sum(false); });
    cache.add("hit_rate", stat_unit::fraction, "hits / (hits + misses)", [sum] {
        const uint64_t h = sum(true), m = sum(false);
        return ratio(static_cast<double>(h), static_cast<double>(h + m));
    });
    for (int s = 0; s < 2; ++s) {
        const texel_stream* t = streams[s];
        stat_group& g = cache.group(stream_names[s]);
        g.add("hits", stat_unit::lookups, std::string("cache hits, ") + stream_names[s] + " stream",
              [t] { return t->cache() ? t->cache()->hits() : 0; });
        g.add("misses", stat_unit::lookups, std::string("cache misses, ") + stream_names[s] + " stream",
              [t] { return t->cache() ? t->cache()->misses() : 0; });
    }
}

}  // namespace bumpsim
