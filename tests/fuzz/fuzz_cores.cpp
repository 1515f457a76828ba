// libFuzzer: the rotation and illumination cores (model/rotation.h, model/illumination.h),
// every algorithm, in float and in bit-accurate configurations chosen by the input. Any finite
// vectors (reduced into phi in [0, 2 pi), theta in [0, pi], the range rotate() is given) give
// finite results in range: phi in [0, 2 pi), theta in [0, pi], non-negative light terms, an
// 8-bit intensity in 0..255. A violation aborts (a crash for libFuzzer); so does UB (UBSan).
// A byte after the ten doubles picks one rotation and one illumination algorithm; without it
// (the seeds and the saved findings) every algorithm runs. Building an algorithm builds its
// tables (up to 2^16 entries each, seconds under ASan at 16 bits), so one pair per input keeps
// new configurations cheap enough for libFuzzer to explore.
#include "model/illumination.h"
#include "model/rotation.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <tuple>

namespace {

using namespace bumpsim;

struct input {
    const uint8_t* data;
    size_t size;
    uint8_t byte() {
        if (size == 0) return 0;
        --size;
        return *data++;
    }
    double real() {
        double v = 0.0;
        if (size >= sizeof v) {
            std::memcpy(&v, data, sizeof v);
            data += sizeof v;
            size -= sizeof v;
        }
        return v;
    }
};

// Any finite double as an angle of the documented input range.
polar reduce(double phi, double theta) {
    double p = std::fmod(phi, 2.0 * M_PI);
    if (p < 0.0) p += 2.0 * M_PI;
    if (!(p < 2.0 * M_PI)) p = 0.0;  // -tiny + 2 pi rounds to 2 pi
    double t = std::fabs(std::fmod(theta, 2.0 * M_PI));
    if (t > M_PI) t = 2.0 * M_PI - t;
    return {p, t};
}

void require(bool ok) {
    if (!ok) std::abort();
}

void require_polar_in_range(const polar& p) {
    require(std::isfinite(p.phi) && std::isfinite(p.theta));
    require(p.phi >= 0.0 && p.phi < 2.0 * M_PI && p.theta >= 0.0 && p.theta <= M_PI);
}

numeric_config config_from(input& in) {
    numeric_config c;
    const uint8_t kind = in.byte();
    c.float_mode = kind % 4 == 0;
    if (!c.float_mode) {
        c.index_bits = 4 + in.byte() % 13;   // 4..16
        c.entry_bits = 8 + in.byte() % 25;   // 8..32
        c.datapath_bits = 16 + in.byte() % 17;  // 16..32
        const uint8_t light = in.byte() % 14;
        c.light_index_bits = light == 0 ? 0 : 3 + light;  // 0 or 4..16
    }
    return c;
}

// Algorithms are costly to build (their tables): kept per configuration and choice, a bounded
// number. `choice` < 0: every algorithm; else one rotation and one illumination from it.
struct algorithms {
    std::vector<std::unique_ptr<rotation_algorithm>> rotations;
    std::vector<std::unique_ptr<illumination_algorithm>> illuminations;
};

algorithms& algorithms_for(const numeric_config& c, bool printed_errata, int choice) {
    static std::map<std::string, algorithms> cache;
    const std::string key = c.describe() + "/" + std::to_string(c.light_index_bits) + "/" +
                            std::to_string(printed_errata) + "/" + std::to_string(choice);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    if (cache.size() >= 32) cache.clear();
    const std::vector<std::string> rotation_names = rotation_algorithm_names();
    const std::vector<std::string> illumination_names = illumination_algorithm_names();
    const size_t rotation_pick = choice < 0 ? 0 : size_t(choice) % rotation_names.size();
    const size_t illumination_pick = choice < 0 ? 0 : size_t(choice) / rotation_names.size() % illumination_names.size();
    algorithms a;
    rotation_options ro;
    ro.printed_e1_halves = printed_errata;
    for (size_t i = 0; i < rotation_names.size(); ++i)
        if (choice < 0 || i == rotation_pick) a.rotations.push_back(make_rotation(rotation_names[i], c, ro));
    illumination_options io;
    io.printed_e8_sign = printed_errata;
    for (size_t i = 0; i < illumination_names.size(); ++i)
        if (choice < 0 || i == illumination_pick)
            a.illuminations.push_back(make_illumination(illumination_names[i], c, phong_params{}, io));
    return cache.emplace(key, std::move(a)).first->second;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    input in{data, size};
    const numeric_config config = config_from(in);
    const uint8_t flags = in.byte();
    double v[10];
    for (double& x : v) {
        x = in.real();
        if (!std::isfinite(x)) return 0;
    }
    const int choice = in.size > 0 ? in.byte() : -1;
    algorithms& algs = algorithms_for(config, flags & 1, choice);
    const polar a = reduce(v[0], v[1]), n = reduce(v[2], v[3]), t = reduce(v[4], v[5]);
    const polar l = reduce(v[6], v[7]), h = reduce(v[8], v[9]);
    const polar* tangent = flags & 2 ? &t : nullptr;
    for (auto& r : algs.rotations) require_polar_in_range(r->rotate(a, n, tangent));
    for (auto& s : algs.illuminations) {
        const shade_result out = s->shade(l, flags & 4 ? &h : nullptr, a);
        require(std::isfinite(out.n_dot_l) && std::isfinite(out.n_dot_h));
        require(std::isfinite(out.diffuse) && std::isfinite(out.specular) && std::isfinite(out.intensity));
        require(out.diffuse >= 0.0 && out.specular >= 0.0);
        const int level = to_8bit(out.intensity);
        require(level >= 0 && level <= 255);
        const double sum = s->accumulate_light(out.intensity, out.intensity);
        require(std::isfinite(sum) && sum >= 0.0);
    }
    return 0;
}
