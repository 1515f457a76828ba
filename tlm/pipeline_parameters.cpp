// The pipeline's configuration keys: its own, then each instance's from its module class
// (static declare_parameters / read_parameters), named after the instance's SystemC name
// (pipeline_instance_names). A new unit or memory declares its keys here, beside the others.
#include "tlm/pipeline.h"

#include "model/errors.h"
#include "tlm/frame_sampler.h"

#include <algorithm>
#include <string>
#include <thread>

namespace bumpsim {

namespace {

using names = pipeline_instance_names;

// The three socket hops, hop.<from>_<to>, and where each sits in pipeline_config.
struct hop_entry {
    std::string name;
    pipeline_config::hop pipeline_config::*config;
};
std::vector<hop_entry> hops() {
    const auto between = [](const char* from, const char* to) { return std::string(from) + "_" + to; };
    return {{between(names::raster, names::bvf), &pipeline_config::raster_bvf},
            {between(names::bvf, names::vru), &pipeline_config::bvf_vru},
            {between(names::vru, names::iu), &pipeline_config::vru_iu}};
}

// The memories, memory.<name>, what each is, where its configuration sits, and whether it
// has a bounded request queue (the two the bump vector fetch reads).
struct memory_entry {
    const char* name;
    const char* what;
    memory_config pipeline_config::*config;
    bool request_queue;
};
const memory_entry memory_entries[] = {
    {names::bvf_memory, "bump vector memory", &pipeline_config::bvf_memory, true},
    {names::texture_memory, "color texture memory", &pipeline_config::texture_memory, true},
    {names::framebuffer, "framebuffer memory", &pipeline_config::framebuffer, false},
    {names::depth_buffer, "depth buffer memory", &pipeline_config::depth_buffer, false},
    {names::light_maps, "light-map memory (iu.algorithm = imem or visa only)", &pipeline_config::light_maps, false},
};

std::string memory_key(const char* name) { return std::string(names::memories) + "." + name; }

constexpr const char* cache_prefix = "cache";  // both texel streams of the BVF have one each
constexpr const char* numeric_prefix = "numeric";

}  // namespace

void pipeline::declare_parameters(parameter_set& p) {
    const pipeline_config d;
    p.declare_real("clock.mhz", d.clock_mhz, "MHz", "clock frequency of every unit and memory", 1.0, 100000.0);
    p.declare_int("hop.latency", static_cast<int64_t>(d.hop_latency), "cycles",
                  "latency of each fragment-batch socket hop (rasterizer->BVF->VRU->IU), unless hop.<from>_<to>.latency is set",
                  0, max_parameter_cycles);
    for (const hop_entry& h : hops()) {
        p.declare_int("hop." + h.name + ".latency", (d.*h.config).latency, "cycles",
                      "latency of the " + h.name + " hop; -1 = hop.latency", -1, max_parameter_cycles);
        p.declare_int("hop." + h.name + ".depth", (d.*h.config).depth, "fragments",
                      "depth of the FIFO at the end of the " + h.name +
                      " hop (the next unit's input); a full FIFO stalls the unit before it; "
                      "below a batch's size it holds one batch; 0 = unbounded", 0, 1 << 20);
    }
    p.declare_int("sim.quantum", static_cast<int64_t>(d.quantum_cycles), "cycles",
                  "temporal-decoupling quantum of the rasterizer (tlm_quantumkeeper): affects host speed only, not results",
                  1, 1000000000);
    p.declare_int("host.threads", 0, "threads",
                  "host threads that rasterize and shade for the timing simulation (N - 1 workers ahead of "
                  "it and the SystemC thread itself when it would wait); 1 = none, the units compute as batches "
                  "pass; 0 = one per core. Changes only the host time: not in "
                  "report.json's configuration, reported as host.threads", 0, 256);
    p.declare_choice("sim.timing", "lt", {"lt", "cycle"},
                     "timing model of the report's timing figures: the loosely-timed model, or the cycle-stepped "
                     "reference (tlm/cycle_reference.h; slower; the same image and counts)");
    frame_sampler::declare_parameters(p, d.sample);
}

void pipeline::declare_module_parameters(parameter_set& p) {
    const pipeline_config d;
    rasterizer::declare_parameters(p, names::raster, d.frame.raster, d.raster);
    bump_vector_fetch::declare_parameters(p, names::bvf, d.frame.texture, d.bvf);
    texel_cache::declare_parameters(p, cache_prefix, d.cache);
    vector_rotation_unit::declare_parameters(p, names::vru, d.frame.shading.rotation, d.vru);
    illumination_unit::declare_parameters(p, names::iu, d.frame.shading, d.iu);

    const numeric_config& n = d.frame.shading.numeric;  // the VRU's and the IU's
    const std::string k = std::string(numeric_prefix) + ".";
    p.declare_bool(k + "float_mode", n.float_mode,
                   "exact functions and unquantised arithmetic instead of ROMs and fixed point");
    p.declare_int(k + "index_bits", n.index_bits, "bits", "ROM table address width", 4, 16);
    p.declare_int(k + "entry_bits", n.entry_bits, "bits", "ROM table entry width", 8, 32);
    p.declare_int(k + "light_index_bits", n.light_index_bits, "bits",
                  "diffuse and specular table address width; 0 = " + k + "index_bits", 0, 16);
    p.declare_int(k + "datapath_bits", n.datapath_bits, "bits", "adder and multiplier width", 16, 32);

    for (const memory_entry& m : memory_entries)
        memory::declare_parameters(p, memory_key(m.name), m.what, d.*m.config, m.request_queue);
}

pipeline_config pipeline::config_from(const parameter_set& p) {
    pipeline_config c;
    c.clock_mhz = p.get_real("clock.mhz");
    c.hop_latency = static_cast<cycle_count>(p.get_int("hop.latency"));
    for (const hop_entry& h : hops()) {
        (c.*h.config).latency = p.get_int("hop." + h.name + ".latency");
        (c.*h.config).depth = static_cast<uint32_t>(p.get_int("hop." + h.name + ".depth"));
    }
    c.quantum_cycles = static_cast<cycle_count>(p.get_int("sim.quantum"));
    c.threads = static_cast<int>(p.get_int("host.threads"));
    if (c.threads == 0) c.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    c.cycle_timing = p.get_string("sim.timing") == "cycle";
    c.sample = frame_sampler::read_parameters(p);
    if (c.sample.enabled() && c.cycle_timing)
        throw user_error("sim.sample < 1 (a sampled frame) runs with sim.timing = \"lt\": the cycle-stepped reference "
                         "simulates the whole frame");

    rasterizer::read_parameters(p, names::raster, c.frame.raster, c.raster);
    bump_vector_fetch::read_parameters(p, names::bvf, c.frame.texture, c.bvf);
    c.cache = texel_cache::read_parameters(p, cache_prefix);
    vector_rotation_unit::read_parameters(p, names::vru, c.frame.shading.rotation, c.vru);
    illumination_unit::read_parameters(p, names::iu, c.frame.shading, c.iu);

    numeric_config& n = c.frame.shading.numeric;
    const std::string k = std::string(numeric_prefix) + ".";
    n.float_mode = p.get_bool(k + "float_mode");
    n.index_bits = static_cast<int>(p.get_int(k + "index_bits"));
    n.entry_bits = static_cast<int>(p.get_int(k + "entry_bits"));
    n.light_index_bits = static_cast<int>(p.get_int(k + "light_index_bits"));
    n.datapath_bits = static_cast<int>(p.get_int(k + "datapath_bits"));
    if (n.light_index_bits != 0 && n.light_index_bits < 4)
        throw user_error(k + "light_index_bits = " + std::to_string(n.light_index_bits) + ": must be 0 (same as " + k +
                         "index_bits) or in [4, 16]");

    for (const memory_entry& m : memory_entries) c.*m.config = memory::read_parameters(p, memory_key(m.name), m.request_queue);
    check_timing_model(c);
    return c;
}

}  // namespace bumpsim
