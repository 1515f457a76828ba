// The pipeline's statistics tree: every figure of report.json but host.* and the configuration.
#include "tlm/pipeline.h"

#include <string>

namespace bumpsim {

void pipeline::register_stats(const pipeline_config& config) {
    const auto cycles = [this] { return frame_cycles(); };
    const raster_counts* rc = &raster.counts();
    const double mhz = config.clock_mhz;

    stat_group& frame = stats_.group("frame");
    frame.add("width", "pixels", "frame width", [this] { return stat_value::of(width_); });
    frame.add("height", "pixels", "frame height", [this] { return stat_value::of(height_); });
    frame.add("cycles", "cycles", "cycles until the last pixel and depth write of the frame completed",
              [this] { return stat_value::of(frame_cycles()); });
    frame.add_real("sim_time_ns", [this, mhz] { return frame_cycles() * 1e3 / mhz; }, "ns",
                   "frame.cycles at the configured clock");
    frame.add_real("clock_mhz", [mhz] { return mhz; }, "MHz", "the configured clock");

    stat_group& tri = stats_.group("triangles");
    tri.add_counter("total", &rc->triangles, "triangles", "triangles in the scene");
    tri.add_counter("culled", &rc->triangles_culled, "triangles", "back faces culled");
    tri.add_counter("dropped", &rc->triangles_dropped, "triangles",
                    "degenerate triangles, or with a vertex behind the eye or far off-screen");

    stat_group& frag = stats_.group("fragments");
    frag.add_counter("generated", &rc->depth_tests, "fragments",
                     "covered samples inside the depth range: each costs one depth test");
    frag.add_counter("shaded", &rc->fragments_shaded, "fragments",
                     "visible fragments, shaded once each (hidden ones never are)");
    frag.add("occluded", "fragments", "generated - shaded: fragments that cost only their depth test",
             [rc] { return stat_value::of(rc->depth_tests - rc->fragments_shaded); });
    frag.add_counter("depth_updates", &rc->depth_updates, "fragments", "depth tests passed");
    frag.add_counter("depth_clipped", &rc->depth_clipped, "fragments",
                     "covered samples outside the depth range [0, 1] (not tested)");
    frag.add_counter("l_interpolated", &rc->l_interpolations, "vectors",
                     "light vectors interpolated (lights x shaded fragments)");
    frag.add_counter("h_interpolated", &rc->h_interpolations, "vectors",
                     "half vectors interpolated (lights x shaded fragments of materials with ks != 0)");
    frag.add("bump_fetched", "fragments", "fragments whose N' was read from a bump map",
             [this] { return stat_value::of(bvf.bump_samples()); });

    stat_group& thr = stats_.group("throughput");
    thr.add_real("fragments_per_cycle", [this, rc] {
        return frame_cycles() ? static_cast<double>(rc->fragments_shaded) / frame_cycles() : 0.0;
    }, "fragments/cycle", "fragments.shaded / frame.cycles");
    thr.add_real("mfragments_per_second", [this, rc, mhz] {
        return frame_cycles() ? rc->fragments_shaded * mhz / frame_cycles() : 0.0;
    }, "Mfragments/s", "shaded fragments per simulated second, at the configured clock");

    stat_group& tables = stats_.group("tables");
    for (int t = 0; t < table_count; ++t) {
        const table_id id = static_cast<table_id>(t);
        tables.group(table_name(id)).add("accesses", "reads",
            std::string("reads of the ") + table_name(id) + " ROM (VRU and IU together)",
            [this, t] { return stat_value::of(ops().table_reads[t]); });
    }

    stat_group& ops_group = stats_.group("ops");
    auto add_ops = [](stat_group& g, std::function<op_counts()> get, const std::string& who) {
        g.add("multiplies", "operations", "multiplications, " + who, [get] { return stat_value::of(get().multiplies); });
        g.add("adds", "operations", "additions and subtractions, " + who, [get] { return stat_value::of(get().adds); });
        g.add("divides", "operations", "divisions, " + who, [get] { return stat_value::of(get().divides); });
        g.add("square_roots", "operations", "square roots, " + who, [get] { return stat_value::of(get().square_roots); });
        g.add("table_accesses", "reads", "ROM table reads, " + who, [get] { return stat_value::of(get().table_accesses()); });
    };
    add_ops(ops_group, [this] { return ops(); }, "VRU and IU");
    add_ops(ops_group.group("vru"), [this] { return vru.algorithm().counts(); }, "vector rotation unit");
    add_ops(ops_group.group("iu"), [this] { return iu.algorithms().counts(); }, "illumination unit");

    stat_group& mem = stats_.group("memory");
    bvf_memory.register_stats(mem.group("bvf"), cycles);
    texture_memory.register_stats(mem.group("texture"), cycles);
    framebuffer.register_stats(mem.group("framebuffer"), cycles);
    depth_buffer.register_stats(mem.group("depth"), cycles);

    const memory* memories[] = {&bvf_memory, &texture_memory, &framebuffer, &depth_buffer};
    auto total_bytes = [memories] {
        uint64_t b = 0;
        for (const memory* m : memories) b += m->bytes_read() + m->bytes_written();
        return b;
    };
    stat_group& bw = stats_.group("bandwidth");
    bw.add("total_bytes", "bytes", "bytes read and written, all four memories",
           [total_bytes] { return stat_value::of(total_bytes()); });
    bw.add_real("bytes_per_fragment", [total_bytes, rc] {
        return rc->fragments_shaded ? static_cast<double>(total_bytes()) / rc->fragments_shaded : 0.0;
    }, "bytes/fragment", "bandwidth.total_bytes / fragments.shaded");
    bw.add_real("bvf_bytes_per_fragment", [this, rc] {
        return rc->fragments_shaded ? static_cast<double>(bvf_memory.bytes_read()) / rc->fragments_shaded : 0.0;
    }, "bytes/fragment", "memory.bvf.bytes_read / fragments.shaded");
    bw.add_real("gbytes_per_second", [this, total_bytes, mhz] {
        return frame_cycles() ? total_bytes() * mhz * 1e-3 / frame_cycles() : 0.0;
    }, "GB/s", "bandwidth.total_bytes / frame.sim_time_ns (1 GB = 1e9 bytes)");

    stat_group& units = stats_.group("units");
    raster.register_stats(units.group("rasterizer"), cycles);
    bvf.register_stats(units.group("bvf"), cycles);
    vru.register_stats(units.group("vru"), cycles);
    iu.register_stats(units.group("iu"), cycles);

    stat_group& cache = stats_.group("cache");
    const texel_stream* streams[] = {&bvf.bump_stream(), &bvf.color_stream()};
    auto sum = [streams](bool hits) {
        uint64_t s = 0;
        for (const texel_stream* t : streams)
            if (t->cache()) s += hits ? t->cache()->hits() : t->cache()->misses();
        return s;
    };
    cache.add("hits", "lookups", "texel cache hits, both streams (0 without a cache)",
              [sum] { return stat_value::of(sum(true)); });
    cache.add("misses", "lookups", "texel cache misses (line fills), both streams",
              [sum] { return stat_value::of(sum(false)); });
    cache.add_real("hit_rate", [sum] {
        const uint64_t h = sum(true), m = sum(false);
        return h + m ? static_cast<double>(h) / (h + m) : 0.0;
    }, "fraction", "hits / (hits + misses)");
    const char* stream_names[] = {"bvf", "texture"};
    for (int s = 0; s < 2; ++s) {
        const texel_stream* t = streams[s];
        stat_group& g = cache.group(stream_names[s]);
        g.add("hits", "lookups", std::string("cache hits, ") + stream_names[s] + " stream",
              [t] { return stat_value::of(t->cache() ? t->cache()->hits() : 0); });
        g.add("misses", "lookups", std::string("cache misses, ") + stream_names[s] + " stream",
              [t] { return stat_value::of(t->cache() ? t->cache()->misses() : 0); });
    }
}

}  // namespace bumpsim
