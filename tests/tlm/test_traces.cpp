// Traces (docs/traces.md): `bumpsim run --vcd --perfetto --stl` as a user runs it, each file
// read back and checked against the report; tracing leaves the report and the image unchanged;
// and, in process, the claim the VCD player rests on: no module reports an event behind
// SystemC time.
#include "test_scenes.h"
#include "tests/support/child_process.h"
#include "tests/support/scratch_files.h"
#include "testbench/pipeline_parameters.h"
#include "tlm/pipeline.h"
#include "traces/trace_vcd.h"

#include <nlohmann/json.hpp>

#include <systemc>
#undef CHECK
#include <catch2/catch.hpp>

#include "tests/tlm/report_fields.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace bumpsim;
using json = nlohmann::json;

namespace {

// fig14: a cube with a colour texture and a bump map, so that all four memories are used;
// lanes that do not divide the items and a cache make the timing less regular.
const std::string frame_args =
    "run --scene fig14 --set frame.width=64 --set frame.height=48 --set vru.lanes=3 --set raster.lanes=2 "
    "--set bvf.sampling=bilinear --set cache.size=1024";

struct traced_run {
    json report;
    std::string png, vcd, perfetto;
    std::map<std::string, std::string> stl;  // memory -> file text
};

traced_run run(const test::scratch_dir& dir, const std::string& name, bool traces) {
    std::string args = frame_args + " --out " + dir / name;
    if (traces)
        args += " --vcd " + dir / (name + ".vcd") + " --perfetto " + dir / (name + ".json") + " --stl " +
                dir / (name + "_stl");
    const test::command_result r = test::run_command_line(std::string(BUMPSIM_EXE) + " " + args, dir.path());
    INFO(r.err);
    REQUIRE(r.status == 0);
    traced_run t;
    t.report = json::parse(test::read_text(dir / name + "/report.json"));
    t.png = test::read_text(dir / name + "/frame.png");
    REQUIRE(!t.png.empty());
    if (traces) {
        t.vcd = test::read_text(dir / (name + ".vcd"));
        t.perfetto = test::read_text(dir / (name + ".json"));
        for (const char* m : {"bvf", "texture", "framebuffer", "depth"})
            t.stl[m] = test::read_text(dir / (name + "_stl/" + m + ".stl"));
    }
    return t;
}

uint64_t field(const json& report, const std::string& dotted) {
    return test::report_field(report, dotted).get<uint64_t>();
}

// A small VCD reader: the declarations ($var in nested $scope), comments, the timescale and
// every value change as (time, value).
struct vcd_data {
    std::string timescale;
    std::vector<std::string> comments;
    std::map<std::string, int> width;                  // dotted name -> bits
    std::map<std::string, std::string> name_of;        // id code -> dotted name
    std::map<std::string, std::vector<std::pair<uint64_t, uint64_t>>> changes;  // name -> (time, value)
    std::vector<uint64_t> times;
    bool has_date = false;

    uint64_t final_value(const std::string& name) const {
        INFO(name);
        REQUIRE(changes.count(name));
        return changes.at(name).back().second;
    }
};

vcd_data parse_vcd(const std::string& text) {
    vcd_data v;
    std::istringstream in(text);
    std::vector<std::string> scopes;
    std::string tok;
    auto until_end = [&](std::vector<std::string>* words) {
        std::string w;
        while (in >> w && w != "$end")
            if (words) words->push_back(w);
    };
    while (in >> tok && tok != "$enddefinitions") {
        std::vector<std::string> words;
        if (tok == "$comment") {
            until_end(&words);
            std::string c;
            for (const std::string& w : words) c += (c.empty() ? "" : " ") + w;
            v.comments.push_back(c);
        } else if (tok == "$timescale") {
            until_end(&words);
            for (const std::string& w : words) v.timescale += w;
        } else if (tok == "$date") {
            v.has_date = true;
            until_end(nullptr);
        } else if (tok == "$scope") {
            until_end(&words);
            REQUIRE(words.size() == 2);
            scopes.push_back(words[1]);
        } else if (tok == "$upscope") {
            until_end(nullptr);
            REQUIRE(!scopes.empty());
            scopes.pop_back();
        } else if (tok == "$var") {
            until_end(&words);  // type width id name [msb:lsb]
            REQUIRE((words.size() == 4 || words.size() == 5));
            std::string name;
            for (const std::string& s : scopes)
                if (s != "SystemC") name += s + ".";
            name += words[3];
            v.width[name] = std::stoi(words[1]);
            v.name_of[words[2]] = name;
        } else {
            until_end(nullptr);  // $version and anything else
        }
    }
    until_end(nullptr);
    uint64_t now = 0;
    auto change = [&](const std::string& id, uint64_t value) {
        INFO("id " << id);
        REQUIRE(v.name_of.count(id));
        v.changes[v.name_of[id]].emplace_back(now, value);
    };
    while (in >> tok) {
        if (tok[0] == '#') {
            now = std::stoull(tok.substr(1));
            v.times.push_back(now);
        } else if (tok == "$comment") {
            until_end(nullptr);
        } else if (tok[0] == '$') {
            continue;  // $dumpvars, $end
        } else if (tok[0] == 'b') {
            std::string id;
            in >> id;
            change(id, std::stoull(tok.substr(1), nullptr, 2));
        } else {
            REQUIRE((tok[0] == '0' || tok[0] == '1'));
            change(tok.substr(1), static_cast<uint64_t>(tok[0] - '0'));
        }
    }
    return v;
}

const char* const units[] = {"raster", "bvf", "vru", "iu"};
const char* const memories[] = {"bvf", "texture", "framebuffer", "depth"};

// The report's figure for a unit's running fragment count.
uint64_t unit_fragments(const json& report, const std::string& u) {
    return u == "raster" ? field(report, "fragments.shaded") : field(report, "units." + u + ".fragments");
}

}  // namespace

TEST_CASE("tracing on leaves the report and the image unchanged, bit for bit", "[traces]") {
    test::scratch_dir dir;
    traced_run off = run(dir, "off", false), on = run(dir, "on", true);
    REQUIRE(off.report.contains("host"));
    off.report.erase("host");
    on.report.erase("host");
    CHECK(off.report.dump() == on.report.dump());
    CHECK(off.png == on.png);
    CHECK(field(on.report, "memory.texture.bytes_read") > 0);  // every memory has traffic here
}

TEST_CASE("the VCD declares every signal, toggles busy and ends on the report's counts", "[traces][vcd]") {
    test::scratch_dir dir;
    const traced_run t = run(dir, "on", true);
    const vcd_data v = parse_vcd(t.vcd);
    CHECK_FALSE(v.has_date);  // the only line that would differ between runs
    CHECK(v.timescale == "1ns");  // 200 MHz: 5 ns per cycle
    bool has_config = false, has_time = false;
    for (const std::string& c : v.comments) {
        has_config = has_config || c.find("configuration: clock.mhz = 200.0") != std::string::npos;
        has_time = has_time || c.find("cycle = time / 5") != std::string::npos;
    }
    CHECK(has_config);
    CHECK(has_time);

    REQUIRE(!v.times.empty());
    CHECK(std::is_sorted(v.times.begin(), v.times.end()));
    CHECK(std::adjacent_find(v.times.begin(), v.times.end()) == v.times.end());  // one block per time
    for (uint64_t time : v.times) CHECK(time % 5 == 0);  // on cycle boundaries
    const uint64_t last_cycle = v.times.back() / 5, frame_cycles = field(t.report, "frame.cycles");
    CHECK(last_cycle >= frame_cycles);
    CHECK(last_cycle <= frame_cycles + field(t.report, "configuration.raster.latency"));

    for (const std::string u : units) {
        INFO("unit " << u);
        const std::string p = "units." + u + ".";
        CHECK(v.width.at(p + "busy") == 1);
        CHECK(v.width.at(p + "fragments") == 64);
        CHECK(v.width.count(p + "queue") == (u == "raster" ? 0u : 1u));
        std::set<uint64_t> busy_values;
        for (const auto& c : v.changes.at(p + "busy")) busy_values.insert(c.second);
        CHECK(busy_values == std::set<uint64_t>{0, 1});
        for (const char* level : {"busy", "in_flight", "mem_wait"}) CHECK(v.final_value(p + level) == 0);
        if (u != "raster") CHECK(v.final_value(p + "queue") == 0);
        CHECK(v.final_value(p + "fragments") == unit_fragments(t.report, u));
        CHECK(v.final_value(p + "batches") == field(t.report, p + "batches"));
        // levels are counts of open intervals: never negative (an unsigned wrap would be huge)
        for (const char* level : {"in_flight", "mem_wait", "queue"})
            if (v.changes.count(p + level))
                for (const auto& c : v.changes.at(p + level)) CHECK(c.second < 1000000);
    }
    CHECK(v.final_value("units.bvf.mem_wait") == 0);
    uint64_t max_bvf_wait = 0;
    for (const auto& c : v.changes.at("units.bvf.mem_wait")) max_bvf_wait = std::max(max_bvf_wait, c.second);
    CHECK(max_bvf_wait > 0);  // bilinear taps through a small cache: batches do wait for data
    for (const std::string m : memories) {
        INFO("memory " << m);
        const std::string p = "memory." + m + ".";
        CHECK(v.final_value(p + "bytes_read") == field(t.report, p + "bytes_read"));
        CHECK(v.final_value(p + "bytes_written") == field(t.report, p + "bytes_written"));
        CHECK(v.final_value(p + "outstanding") == 0);
    }
}

// The time integral of a VCD signal, in cycles x value (5 time units per cycle at 200 MHz).
double vcd_integral(const vcd_data& v, const std::string& name) {
    INFO(name);
    REQUIRE(v.changes.count(name));
    const auto& c = v.changes.at(name);
    double sum = 0;
    for (size_t k = 0; k + 1 < c.size(); ++k) sum += static_cast<double>(c[k].second) * (c[k + 1].first - c[k].first) / 5.0;
    CHECK(c.back().second == 0);  // every interval has closed by the last change
    return sum;
}

double real_field(const json& report, const std::string& dotted) {
    return test::report_field(report, dotted).get<double>();
}

const char* const stall_states[] = {"busy", "blocked", "waiting_for_memory", "starved"};

// Units whose stage keeps whole cycles (one lane) trace the report's stall breakdown exactly;
// with several lanes each boundary of a traced interval is rounded down to a cycle.
double stall_tolerance(const json& report, const std::string& u) {
    return field(report, "configuration." + u + ".lanes") == 1 ? 0.0
                                                               : static_cast<double>(field(report, "units." + u + ".batches")) + 2;
}

TEST_CASE("the VCD's stall states, FIFO occupancy and requests in flight agree with the report", "[traces][vcd]") {
    test::scratch_dir dir;
    // A bounded FIFO and a short request queue and miss queue, so that every state occurs.
    const std::string extra = " --set hop.bvf_vru.depth=4 --set hop.raster_bvf.depth=8 --set memory.bvf.max_outstanding=2"
                              " --set memory.bvf.queue_depth=1 --set cache.miss_queue=1";
    const test::command_result r = test::run_command_line(std::string(BUMPSIM_EXE) + " " + frame_args + extra +
                                                              " --out " + dir / "o" + " --vcd " + dir / "o.vcd",
                                                          dir.path());
    INFO(r.err);
    REQUIRE(r.status == 0);
    const json report = json::parse(test::read_text(dir / "o/report.json"));
    const vcd_data v = parse_vcd(test::read_text(dir / "o.vcd"));
    const double frame = static_cast<double>(field(report, "frame.cycles"));
    std::map<std::string, double> state_totals;
    for (const std::string u : units) {
        INFO("unit " << u);
        const std::string p = "units." + u + ".";
        double all = 0;
        for (const std::string s : stall_states) {
            INFO("state " << s);
            CHECK(v.width.at(p + "stalls." + s) == 1);
            const double traced = vcd_integral(v, p + "stalls." + s);
            CHECK(std::abs(traced - real_field(report, p + "stalls." + s)) <= stall_tolerance(report, u));
            state_totals[s] += traced;
            all += traced;
        }
        CHECK(all == frame);  // one state at a time, over the whole frame
        // exactly one state is 1 at every change
        std::set<uint64_t> times;
        for (const std::string s : stall_states)
            for (const auto& c : v.changes.at(p + "stalls." + s)) times.insert(c.first);
        for (uint64_t time : times) {
            int ones = 0;
            for (const std::string s : stall_states) {
                const auto& c = v.changes.at(p + "stalls." + s);
                auto it = std::upper_bound(c.begin(), c.end(), std::make_pair(time, ~uint64_t{0}));
                ones += it != c.begin() && std::prev(it)->second == 1;
            }
            if (time / 5 < field(report, "frame.cycles")) CHECK(ones == 1);
        }
        if (u == "raster") continue;
        CHECK(vcd_integral(v, p + "fifo") / frame == Approx(real_field(report, p + "input_fifo.mean_occupancy")));
        uint64_t most = 0;
        for (const auto& c : v.changes.at(p + "fifo")) most = std::max(most, c.second);
        CHECK(most <= field(report, p + "input_fifo.max_occupancy"));
        CHECK(most > 0);
    }
    for (const std::string s : {"blocked", "waiting_for_memory"}) CHECK(state_totals[s] > 0);  // the bounds bind
    for (const std::string m : memories) {
        INFO("memory " << m);
        const std::string p = "memory." + m + ".";
        CHECK(vcd_integral(v, p + "in_flight") / frame == Approx(real_field(report, p + "in_flight.mean")));
        uint64_t most = 0;
        for (const auto& c : v.changes.at(p + "in_flight")) most = std::max(most, c.second);
        CHECK(most == field(report, p + "in_flight.max"));
    }
    CHECK(field(report, "memory.bvf.in_flight.max") <= 2);  // max_outstanding
}

TEST_CASE("the Perfetto trace is valid JSON whose slices nest on every track", "[traces][perfetto]") {
    test::scratch_dir dir;
    const traced_run t = run(dir, "on", true);
    const json j = json::parse(t.perfetto);
    CHECK(j["otherData"]["configuration"]["clock"]["mhz"] == 200.0);
    CHECK(j["otherData"]["configuration"]["vru"]["lanes"] == 3);
    CHECK(j["otherData"]["time_scale"].get<std::string>().find("1 cycle") != std::string::npos);

    struct slice {
        double ts, end;
    };
    std::map<int, std::vector<slice>> tracks;
    std::map<int, uint64_t> fragments;
    std::map<int, std::string> thread_names;
    std::map<std::string, std::vector<const json*>> counters;
    for (const json& e : j["traceEvents"]) {
        const std::string ph = e["ph"];
        if (ph == "X") {
            const double ts = e["ts"], dur = e["dur"];
            REQUIRE(dur >= 0);
            tracks[e["tid"]].push_back({ts, ts + dur});
            fragments[e["tid"]] += e["args"]["fragments"].get<uint64_t>();
        } else if (ph == "M" && e["name"] == "thread_name") {
            thread_names[e["tid"]] = e["args"]["name"];
        } else if (ph == "C") {
            counters[e["name"]].push_back(&e);
        }
    }
    for (int tid = 1; tid <= 4; ++tid) {
        const std::string u = units[tid - 1];
        INFO("track " << u);
        CHECK(thread_names[tid] == u);
        std::vector<slice>& s = tracks[tid];
        REQUIRE(!s.empty());
        // Sorted by start (longest first on a tie), each slice lies inside or after the open ones.
        std::sort(s.begin(), s.end(), [](const slice& a, const slice& b) {
            return a.ts != b.ts ? a.ts < b.ts : a.end > b.end;
        });
        std::vector<slice> open;
        int nested = 0;
        for (const slice& x : s) {
            while (!open.empty() && open.back().end <= x.ts) open.pop_back();
            if (!open.empty()) {
                CHECK(x.end <= open.back().end);  // inside, never partly over
                if (x.end > x.ts) ++nested;       // (a zero-length slice may sit at another's start)
            }
            open.push_back(x);
        }
        CHECK(nested == 0);  // the occupancies of one stage are sequential
        CHECK(fragments[tid] == unit_fragments(t.report, u));
        if (u != "raster") CHECK(s.size() == field(t.report, "units." + u + ".batches"));
    }
    // The stall counters: each state's fraction x window length adds up to the report's cycles.
    for (const std::string u : units) {
        INFO("unit " << u);
        const auto& cs = counters["units." + u + ".stalls"];
        REQUIRE(cs.size() >= 2);
        for (const std::string s : stall_states) {
            double cycles = 0;
            for (size_t k = 0; k + 1 < cs.size(); ++k)
                cycles += (*cs[k])["args"][s].get<double>() *
                          ((*cs[k + 1])["ts"].get<double>() - (*cs[k])["ts"].get<double>());
            CHECK(std::abs(cycles - real_field(t.report, "units." + u + ".stalls." + s)) <=
                  stall_tolerance(t.report, u) + 1e-6);
        }
    }
    // Bandwidth counters: rate x window length adds up to the report's bytes.
    for (const std::string m : memories) {
        INFO("memory " << m);
        const auto& cs = counters["memory." + m];
        REQUIRE(cs.size() >= 2);
        double read = 0, written = 0;
        for (size_t k = 0; k + 1 < cs.size(); ++k) {
            const double len = (*cs[k + 1])["ts"].get<double>() - (*cs[k])["ts"].get<double>();
            read += (*cs[k])["args"]["read_bytes_per_cycle"].get<double>() * len;
            written += (*cs[k])["args"]["write_bytes_per_cycle"].get<double>() * len;
        }
        CHECK(read == Approx(static_cast<double>(field(t.report, "memory." + m + ".bytes_read"))));
        CHECK(written == Approx(static_cast<double>(field(t.report, "memory." + m + ".bytes_written"))));
    }
    // Utilization x window length adds up to the stage's busy cycles: exactly with one lane;
    // with several, each batch's occupancy is rounded (down at both ends), by under a cycle.
    for (int tid = 1; tid <= 4; ++tid) {
        const std::string u = units[tid - 1];
        INFO("unit " << u);
        const auto& cs = counters["units." + u];
        double busy = 0;
        for (size_t k = 0; k + 1 < cs.size(); ++k) {
            const double utilization = (*cs[k])["args"]["utilization"];
            CHECK(utilization >= 0.0);
            CHECK(utilization <= 1.0);
            busy += utilization * ((*cs[k + 1])["ts"].get<double>() - (*cs[k])["ts"].get<double>());
        }
        const double expected = t.report["units"][u]["busy_cycles"];
        const bool one_lane = field(t.report, "configuration." + u + ".lanes") == 1;
        if (one_lane)
            CHECK(busy == Approx(expected));
        else
            CHECK(std::abs(busy - expected) <= static_cast<double>(tracks[tid].size()));
    }
}

TEST_CASE("each .stl memory trace is DRAMSys syntax and adds up to the report's bytes", "[traces][stl]") {
    test::scratch_dir dir;
    const traced_run t = run(dir, "on", true);
    const std::regex request(R"(^(\d+): \((\d+)\) (read|write) 0x[0-9a-f]+$)");
    for (const std::string m : memories) {
        INFO("memory " << m);
        std::istringstream in(t.stl.at(m));
        std::string line;
        uint64_t bytes[2] = {0, 0}, count[2] = {0, 0}, last = 0;
        bool configuration = false;
        while (std::getline(in, line)) {
            if (line[0] == '#') {
                configuration = configuration || line.find("clock.mhz = 200.0") != std::string::npos;
                continue;
            }
            std::smatch g;
            INFO(line);
            REQUIRE(std::regex_match(line, g, request));
            const uint64_t cycle = std::stoull(g[1]);
            CHECK(cycle >= last);  // an absolute trace is played in time order
            last = cycle;
            const int w = g[3] == "write";
            bytes[w] += std::stoull(g[2]);
            ++count[w];
        }
        CHECK(configuration);
        CHECK(bytes[0] == field(t.report, "memory." + m + ".bytes_read"));
        CHECK(bytes[1] == field(t.report, "memory." + m + ".bytes_written"));
        CHECK(count[0] == field(t.report, "memory." + m + ".reads"));
        CHECK(count[1] == field(t.report, "memory." + m + ".writes"));
    }
}

TEST_CASE("traces are the same bytes from run to run", "[traces][determinism]") {
    test::scratch_dir dir;
    const traced_run a = run(dir, "a", true), b = run(dir, "b", true);
    CHECK(a.vcd == b.vcd);
    CHECK(a.perfetto == b.perfetto);
    CHECK(a.stl == b.stl);
}

TEST_CASE("trace options with a path that cannot be written exit 2 and write nothing", "[traces][errors]") {
    test::scratch_dir dir;
    test::write_text(dir / "a_file", "x");
    std::filesystem::create_directory(dir / "a_folder");
    const std::pair<std::string, std::string> cases[] = {
        {"--stl " + dir / "a_file", "--stl"},
        {"--vcd " + dir / "missing/x.vcd", "x.vcd"},
        {"--perfetto " + dir / "missing/x.json", "x.json"},
        {"--vcd " + dir / "a_folder", "a_folder: is a directory"},  // found before the simulation
        {"--perfetto " + dir / "a_folder", "a_folder: is a directory"},
        {"--record-fragments " + dir / "a_folder", "a_folder: is a directory"},
    };
    for (const auto& [option, named] : cases) {
        INFO(option);
        const test::command_result r = test::run_command_line(
            std::string(BUMPSIM_EXE) + " run --set frame.width=16 --set frame.height=16 --out " + dir / "out" + " " +
                option,
            dir.path());
        CHECK(r.status == 2);
        CHECK(r.err.find(named) != std::string::npos);
        CHECK(test::read_text(dir / "out/report.json").empty());
        CHECK_FALSE(std::filesystem::exists(dir / "out"));  // no empty --out folder left
    }
}

namespace {

// Checks, at every event, that no cycle reported lies behind SystemC time (trace_tap.h).
struct time_check_tap : trace_tap {
    const clock_domain* clock = nullptr;
    uint64_t events = 0, behind = 0;
    void check(cycle_count c) {
        if (c < clock->at(sc_core::SC_ZERO_TIME)) ++behind;
    }
    void on_batch(const batch_record& b) override {
        ++events;
        for (cycle_count c : {b.arrival, b.start, b.end, b.finish, b.leave}) check(c);
    }
    void on_memory(const memory_record& r) override {
        ++events;
        check(r.issued);
        check(r.complete);
    }
};

}  // namespace

TEST_CASE("no module reports an event behind SystemC time, and several pipelines trace apart",
          "[traces][vcd]") {
    // Several pipelines in one simulation (their rasterizers sync at different times), a short
    // quantum (many syncs), lanes, spans, a cache and occlusion.
    scene_data quad = test::full_screen_quad({64, 48, true, true});
    test::add_occluder(quad);
    std::vector<pipeline_config> configs(3, test::small_config());
    configs[0].quantum_cycles = 7;
    configs[1].vru.lanes = 3;
    configs[1].raster.lanes = 2;
    configs[1].frame.raster.block_width = 16;
    configs[1].frame.raster.block_height = 1;
    configs[2].cache.size_bytes = 512;
    configs[2].frame.texture.sampling = sampling_mode::bilinear;
    configs[2].quantum_cycles = 100;
    std::vector<std::unique_ptr<pipeline>> ps;
    std::vector<trace_recorder> recs(configs.size());
    std::vector<time_check_tap> checks(configs.size());
    std::vector<trace_fanout> fans(configs.size());
    for (size_t i = 0; i < configs.size(); ++i) {
        const std::string n = "p" + std::to_string(i);
        ps.push_back(std::make_unique<pipeline>(n.c_str(), quad, configs[i]));

        checks[i].clock = &ps[i]->clock();
        fans[i].add(&checks[i]);
        fans[i].add(&recs[i]);
        ps[i]->attach(&fans[i]);
    }
    simulate();
    for (size_t i = 0; i < configs.size(); ++i) {
        INFO("pipeline " << i);
        REQUIRE(ps[i]->finished());
        CHECK(checks[i].events > 100);
        CHECK(checks[i].behind == 0);
        ps[i]->end_trace();
        std::ostringstream text;
        write_vcd(text, recs[i], trace_header{"test", ps[i]->clock().mhz(), json::object()});
        const vcd_data v = parse_vcd(text.str());
        CHECK(v.final_value("units.iu.fragments") == ps[i]->stats().value("units.iu.fragments").count);
        CHECK(v.final_value("memory.framebuffer.bytes_written") ==
              ps[i]->stats().value("memory.framebuffer.bytes_written").count);
    }
}

TEST_CASE("a module's SystemC name names its statistics, its trace source and its configuration keys",
          "[traces][names]") {
    const scene_data quad = test::full_screen_quad();
    pipeline p("p", quad, test::small_config());
    parameters params;
    declare_pipeline_parameters(params);
    std::vector<std::string> unit_names, memory_names;  // the components, as the hierarchy has them
    std::function<void(const sc_core::sc_object&)> walk = [&](const sc_core::sc_object& o) {
        for (const sc_core::sc_object* child : o.get_child_objects()) {
            if (const auto* c = dynamic_cast<const pipeline_component*>(child))
                (c->role() == component_kind::unit ? unit_names : memory_names).push_back(child->basename());
            walk(*child);
        }
    };
    walk(p);
    CHECK(unit_names == std::vector<std::string>(std::begin(units), std::end(units)));
    CHECK(memory_names == std::vector<std::string>(std::begin(memories), std::end(memories)));
    CHECK(std::string(p.memory.depth.name()) == "p.memory.depth");

    // Nothing is registered by hand: the report's units and memories are the hierarchy's.
    const stat_group* unit_stats = p.stats().find_group(unit_group);
    const stat_group* memory_stats = p.stats().find_group(memory_group);
    REQUIRE(unit_stats);
    REQUIRE(memory_stats);
    std::vector<std::string> unit_groups, memory_groups;
    for (const auto& g : unit_stats->children()) unit_groups.push_back(g->name());
    for (const auto& g : memory_stats->children()) memory_groups.push_back(g->name());
    CHECK(unit_groups == unit_names);
    CHECK(memory_groups == memory_names);

    std::vector<std::string> traced_units;
    for (const trace_sources::unit& u : p.trace_sources().units) traced_units.push_back(u.name);
    CHECK(traced_units == unit_names);
    CHECK(p.trace_sources().memories == memory_names);
    CHECK_FALSE(p.trace_sources().units.front().has_input);  // the rasterizer: the batches' source
    for (size_t u = 1; u < unit_names.size(); ++u) CHECK(p.trace_sources().units[u].has_input);

    for (const std::string& u : unit_names) {
        INFO("unit " << u);
        CHECK_NOTHROW(p.stats().value("units." + u + ".utilization"));
        for (const char* key : {".latency", ".interval", ".lanes"}) CHECK(params.has(u + key));
    }
    for (const std::string& m : memory_names) {
        INFO("memory " << m);
        CHECK_NOTHROW(p.stats().value("memory." + m + ".utilization"));
        for (const char* key : {".latency", ".bytes_per_cycle", ".max_outstanding"})
            CHECK(params.has("memory." + m + key));
    }
}

TEST_CASE("a module declares its configuration keys under the name it is given", "[names][config]") {
    parameters p;
    memory::declare_parameters(p, "memory.scratch", "scratch memory", memory_config{7, 4, 3, 5}, true);
    CHECK(p.get("memory.scratch.latency").description.find("scratch memory") != std::string::npos);
    CHECK(p.get("memory.scratch.bytes_per_cycle").unit == "bytes/cycle");
    p.set("memory.scratch.bytes_per_cycle=2");
    const memory_config m = memory::read_parameters(p, "memory.scratch", true);
    CHECK(m.latency == 7);
    CHECK(m.bytes_per_cycle == 2);
    CHECK(m.max_outstanding == 3);
    CHECK(m.queue_depth == 5);
    memory::declare_parameters(p, "memory.plain", "memory without a request queue", memory_config{}, false);
    CHECK_FALSE(p.has("memory.plain.queue_depth"));
    CHECK(memory::read_parameters(p, "memory.plain", false).queue_depth == 0);
    CHECK_THROWS_WITH(p.set("memory.scratch.bytes_per_cycle=0"), Catch::Contains("memory.scratch.bytes_per_cycle"));

    vector_rotation_unit::declare_parameters(p, "vru2", "exact-angular", unit_timing{3, 2, 1});
    p.set("vru2.lanes=4");
    std::string algorithm;
    unit_timing t;
    vector_rotation_unit::read_parameters(p, "vru2", algorithm, t);
    CHECK(algorithm == "exact-angular");
    CHECK(t.latency == 3);
    CHECK(t.interval == 2);
    CHECK(t.lanes == 4);

    texel_cache::declare_parameters(p, "l2", cache_config{});
    p.set("l2.size=100");  // not a whole number of 32-byte, 4-way sets
    CHECK_THROWS_WITH(texel_cache::read_parameters(p, "l2"), Catch::Contains("l2.size = 100") && Catch::Contains("l2.line x l2.ways"));
    p.set("l2.size=256");
    CHECK(texel_cache::read_parameters(p, "l2").sets() == 2);

    raster_options r;
    rasterizer::declare_parameters(p, "raster2", r, unit_timing{});
    p.set("raster2.batch=span");
    p.set("raster2.span_length=5");
    rasterizer::read_parameters(p, "raster2", r, t);
    CHECK(r.block_width == 5);
    CHECK(r.block_height == 1);
    CHECK(p.get("raster2.batch").description.find("raster2.span_length") != std::string::npos);
}

TEST_CASE("the modules' keys default to the pipeline configuration's defaults", "[names][config]") {
    parameters params;
    declare_pipeline_parameters(params);
    params.set("host.threads=1");
    const pipeline_config c = pipeline_config_from(params);
    const pipeline_config d;
    CHECK(c.clock_mhz == d.clock_mhz);
    CHECK(c.hop_latency == d.hop_latency);
    for (auto h : {&pipeline_config::raster_bvf, &pipeline_config::bvf_vru, &pipeline_config::vru_iu}) {
        CHECK((c.*h).latency == (d.*h).latency);
        CHECK((c.*h).depth == (d.*h).depth);
    }
    CHECK(c.quantum_cycles == d.quantum_cycles);
    CHECK(c.threads == 1);
    CHECK(c.cycle_timing == d.cycle_timing);
    for (auto u : {&pipeline_config::raster, &pipeline_config::bvf, &pipeline_config::vru, &pipeline_config::iu}) {
        CHECK((c.*u).latency == (d.*u).latency);
        CHECK((c.*u).interval == (d.*u).interval);
        CHECK((c.*u).lanes == (d.*u).lanes);
    }
    for (auto m : {&pipeline_config::bvf_memory, &pipeline_config::texture_memory, &pipeline_config::framebuffer,
                          &pipeline_config::depth_buffer}) {
        CHECK((c.*m).latency == (d.*m).latency);
        CHECK((c.*m).bytes_per_cycle == (d.*m).bytes_per_cycle);
        CHECK((c.*m).max_outstanding == (d.*m).max_outstanding);
        CHECK((c.*m).queue_depth == (d.*m).queue_depth);
    }
    CHECK(c.cache.size_bytes == d.cache.size_bytes);
    CHECK(c.cache.line_bytes == d.cache.line_bytes);
    CHECK(c.cache.ways == d.cache.ways);
    CHECK(c.cache.miss_queue == d.cache.miss_queue);
    const raster_options& r = c.frame.raster;
    CHECK(r.block_width == d.frame.raster.block_width);
    CHECK(r.block_height == d.frame.raster.block_height);
    CHECK(r.interpolation == d.frame.raster.interpolation);
    CHECK(r.per_fragment_vectors == d.frame.raster.per_fragment_vectors);
    CHECK(r.subpixel_bits == d.frame.raster.subpixel_bits);
    CHECK(r.cull_backfaces == d.frame.raster.cull_backfaces);
    const texture_options& t = c.frame.texture;
    CHECK(t.normal_format == d.frame.texture.normal_format);
    CHECK(t.phi_bits == d.frame.texture.phi_bits);
    CHECK(t.theta_bits == d.frame.texture.theta_bits);
    CHECK(t.layout == d.frame.texture.layout);
    CHECK(t.tile_size == d.frame.texture.tile_size);
    CHECK(t.sampling == d.frame.texture.sampling);
    CHECK(t.twist_correction == d.frame.texture.twist_correction);
    const shading_options& s = c.frame.shading;
    CHECK(s.rotation == d.frame.shading.rotation);
    CHECK(s.illumination == d.frame.shading.illumination);
    CHECK(s.illumination_extras.printed_e8_sign == d.frame.shading.illumination_extras.printed_e8_sign);
    CHECK(s.illumination_extras.specular_gate == d.frame.shading.illumination_extras.specular_gate);
    CHECK(s.numeric.float_mode == d.frame.shading.numeric.float_mode);
    CHECK(s.numeric.index_bits == d.frame.shading.numeric.index_bits);
    CHECK(s.numeric.entry_bits == d.frame.shading.numeric.entry_bits);
    CHECK(s.numeric.light_index_bits == d.frame.shading.numeric.light_index_bits);
    CHECK(s.numeric.datapath_bits == d.frame.shading.numeric.datapath_bits);
}
