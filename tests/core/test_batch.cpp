// Batch arithmetic (model/datapath.h, "Batch arithmetic"): shade_batch gives the results and the
// counts of the scalar calls, bit for bit, for every algorithm, in float and
// bit-accurate mode, at several table widths, for batches shorter than, as long as and longer
// than the lane arrays, and on the domain edges.
#include "model/illumination.h"
#include "model/rotation.h"
#include "rotation_support.h"

#include <catch2/catch.hpp>

#include <cstring>

using namespace bumpsim;
using namespace bumpsim::testing;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const shade_result& a, const shade_result& b) {
    return same_bits(a.n_dot_l, b.n_dot_l) && same_bits(a.n_dot_h, b.n_dot_h) && same_bits(a.diffuse, b.diffuse) &&
           same_bits(a.specular, b.specular) && same_bits(a.intensity, b.intensity);
}

// Random inputs, then every edge case (theta 0 and pi, the poles, phi at 0 and just below 2 pi,
// Z = 0, y_k at +-1, A = +-N, ...), and angles outside the input range (wrapped, clamped).
std::vector<rotation_input> batch_inputs() {
    auto v = random_rotation_inputs(600, 97);
    const auto edges = adversarial_rotation_inputs();
    v.insert(v.end(), edges.begin(), edges.end());
    v.push_back({{-0.25, 0.5}, {two_pi + 0.5, 1.0}});
    v.push_back({{7.0 * two_pi, -0.1}, {0.0, pi + 0.1}});
    return v;
}

std::vector<numeric_config> configs() {
    std::vector<numeric_config> c{float_config()};
    for (int bits : {6, 10, 14}) c.push_back(table_config(bits));
    numeric_config narrow = table_config(8);  // formats read at run time (not the paper's)
    narrow.datapath_bits = 24;
    c.push_back(narrow);
    return c;
}

// Batch lengths around the lane count: 1, N - 1, N, N + 1, and a long one.
std::vector<size_t> batch_lengths() { return {1, batch_lanes - 1, batch_lanes, batch_lanes + 1, 3 * batch_lanes + 1}; }

}  // namespace

TEST_CASE("shade_batch: the results and counts of shade(), bit for bit", "[batch]") {
    const auto inputs = batch_inputs();
    phong_params phong;
    phong.ks = 0.4;
    for (const std::string& name : illumination_algorithm_names()) {
        for (const numeric_config& config : configs()) {
            for (const bool with_h : {false, true}) {
                INFO(name << ", " << config.describe() << (with_h ? ", with H" : ", without H"));
                auto scalar = make_illumination(name, config, phong);
                auto batch = make_illumination(name, config, phong);
                std::vector<polar> l, h, n;
                for (size_t i = 0; i < inputs.size(); ++i) {
                    l.push_back(inputs[i].a);
                    h.push_back(inputs[(i + 7) % inputs.size()].a);
                    n.push_back(inputs[i].n);
                }
                std::vector<shade_result> expected;
                for (size_t i = 0; i < inputs.size(); ++i)
                    expected.push_back(scalar->shade(l[i], with_h ? &h[i] : nullptr, n[i]));
                std::vector<shade_result> out(inputs.size());
                size_t done = 0;
                for (size_t k = 0; done < inputs.size(); ++k) {
                    const size_t length = std::min(batch_lengths()[k % batch_lengths().size()], inputs.size() - done);
                    batch->shade_batch(l.data() + done, with_h ? h.data() + done : nullptr, n.data() + done,
                                       out.data() + done, length);
                    done += length;
                }
                size_t mismatches = 0;
                for (size_t i = 0; i < inputs.size(); ++i) mismatches += !same_bits(out[i], expected[i]);
                CHECK(mismatches == 0);
                CHECK(batch->counts() == scalar->counts());
            }
        }
    }
}
