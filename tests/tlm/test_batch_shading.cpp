// The batch form of the shading (model/render/shading.h, illuminate_fragments): the pixels and
// counts of the per-fragment form, bit for bit, over batches of a 2 x 2 block's fragments of
// several materials, with and without H, rotated or not, one or two lights.
#include "model/render/shading.h"

#include <catch2/catch.hpp>

#include <cstring>

using namespace bumpsim;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const polar& a, const polar& b) { return same_bits(a.phi, b.phi) && same_bits(a.theta, b.theta); }

// Directions over the sphere, the poles and the wrap of phi included.
std::vector<polar> directions() {
    std::vector<polar> v;
    for (double theta : {0.0, 0.3, pi / 2, 2.0, pi})
        for (double phi : {0.0, 1.0, pi, 5.0, std::nextafter(two_pi, 0.0)}) v.push_back({phi, theta});
    for (int i = 0; i < 200; ++i) v.push_back({std::fmod(i * 2.399963, two_pi), std::fmod(i * 0.7390851, pi)});
    return v;
}

std::vector<numeric_config> configs() {
    numeric_config float_mode;
    float_mode.float_mode = true;
    std::vector<numeric_config> c{float_mode};
    for (int bits : {6, 10, 14}) {
        numeric_config t;
        t.index_bits = bits;
        c.push_back(t);
    }
    return c;
}

}  // namespace

TEST_CASE("illuminate_fragments: the pixels and counts of illuminate_fragment",
          "[batch]") {
    const auto d = directions();
    scene_data scene;
    scene.objects.resize(3);
    scene.objects[0].phong.ks = 0.5;  // specular
    scene.objects[1].phong.ks = 0.0;  // diffuse only
    scene.objects[2].phong.ks = 0.5;
    scene.objects[2].phong.kd = 0.3;  // another material
    for (const char* rotation : {"paper", "exact-angular", "cartesian"}) {
      for (const char* illumination : {"paper", "kim", "cartesian"}) {
        for (const numeric_config& config : configs()) {
            INFO(rotation << ", " << illumination << ", " << config.describe());
            shading_options options;
            options.rotation = rotation;
            options.illumination = illumination;
            options.numeric = config;
            std::vector<fragment> fragments;
            for (size_t i = 0; i + 2 < d.size(); i += 3) {
                fragment f;
                f.object = static_cast<int>(i / 3 % 3);
                f.specular = scene.objects[f.object].phong.ks != 0.0;
                f.light_count = static_cast<uint8_t>(1 + i % 2);
                f.unrotated = i % 5 == 0;
                f.n = d[i];
                f.n_perturbed = d[(i * 7 + 1) % d.size()];
                for (int k = 0; k < f.light_count; ++k) {
                    f.l[k] = d[(i + 1 + k) % d.size()];
                    f.h[k] = d[(i * 3 + 2 - k) % d.size()];
                }
                f.base_color = {200, 100, 50, 255};
                fragments.push_back(f);
            }
            std::vector<fragment> expected = fragments;
            auto scalar_rotation = make_rotation(rotation, config);
            illumination_bank scalar_bank(scene, options);
            for (fragment& f : expected) {
                rotate_fragment(*scalar_rotation, f);
                illuminate_fragment(scalar_bank.for_object(f.object), f);
            }
            auto batch_rotation = make_rotation(rotation, config);
            illumination_bank batch_bank(scene, options);
            shading_batch scratch;
            for (size_t first = 0; first < fragments.size(); first += 4) {  // batches of a 2 x 2 block
                fragment* begin = fragments.data() + first;
                fragment* end = fragments.data() + std::min(first + 4, fragments.size());
                for (fragment* f = begin; f != end; ++f) rotate_fragment(*batch_rotation, *f);
                illuminate_fragments(batch_bank, begin, end, scratch);
            }
            size_t mismatches = 0;
            for (size_t i = 0; i < fragments.size(); ++i) {
                const fragment &f = fragments[i], &e = expected[i];
                bool same = same_bits(f.intensity, e.intensity) && f.pixel == e.pixel;
                for (int k = 0; k < f.light_count; ++k) same = same && same_bits(f.l_ref[k], e.l_ref[k]) && same_bits(f.h_ref[k], e.h_ref[k]);
                mismatches += !same;
            }
            CHECK(mismatches == 0);
            CHECK(batch_rotation->counts() == scalar_rotation->counts());
            CHECK(batch_bank.counts() == scalar_bank.counts());
        }
      }
    }
}
