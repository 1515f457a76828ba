// What the vector rotation unit and the illumination unit do to one fragment, shared by the
// SystemC units (tlm/) and the plain loop (model/render/reference_loop.h), so that both compute the
// same pixels bit for bit.
#pragma once

#include "model/render/fragment.h"
#include "model/illumination.h"
#include "model/rotation.h"
#include "model/render/scene_data.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace bumpsim {

struct shading_options {
    std::string rotation = "paper";      // make_rotation name
    std::string illumination = "paper";  // make_illumination name
    numeric_config numeric;
    illumination_options illumination_extras;
};

// An object without a bump map needs no rotation: its perturbed normal is N itself, and N.L
// and N.H are the same angular dot products as N'.L' and N'.H' in N's reference space. The
// BVF (and the threads that shade ahead) mark its fragments `unrotated`.
inline bool bypasses_rotation(const scene_object& o) { return o.bump_map < 0; }

// Every light's L (and, when f.specular, H) into the reference space of the interpolated normal;
// nothing for an unrotated fragment.
void rotate_fragment(rotation_algorithm& rotation, fragment& f);
// The vector rotations a fragment (or its fragment_timing record) needs: lights x (1 + specular),
// 0 when unrotated.
template <class Record>
uint64_t rotations_of(const Record& f) {
    return f.unrotated ? 0 : static_cast<uint64_t>(f.light_count) * (f.specular ? 2 : 1);
}
// What the IU shades with: N', L', H' in reference space, or N, L, H for an unrotated fragment.
const polar& shading_normal(const fragment& f);
const polar& shading_light(const fragment& f, int k);
const polar& shading_half(const fragment& f, int k);
// Phong through the light tables for every light (ambient once), times the base color:
// f.intensity and f.pixel. An unrotated fragment is shaded from n, l, h directly.
void illuminate_fragment(illumination_algorithm& illumination, fragment& f);
// The illumination unit's algorithm for every object: one instance (with its light tables) per
// distinct material, since the diffuse and specular tables hold ka, kd, ks and n.
class illumination_bank {
public:
    illumination_bank(const scene_data& scene, const shading_options& options);
    illumination_algorithm& for_object(int object) { return *algorithms_[of_object_[object]]; }
    // Every instance's counts, summed.
    op_counts counts() const;
    void reset_counts();  // every instance's (its tables stay built)
    size_t materials() const { return algorithms_.size(); }
    size_t material_of(int object) const { return of_object_[object]; }
    const illumination_algorithm& material(size_t i) const { return *algorithms_[i]; }

private:
    std::vector<std::unique_ptr<illumination_algorithm>> algorithms_;
    std::vector<size_t> of_object_;
};

// The staging arrays of a batch's illuminations (inputs and results, as arrays for the lane
// datapath): kept from batch to batch, so that a batch in steady state allocates nothing.
struct shading_batch {
    std::vector<polar> l, h, normal;  // of one material: L', H', N'
    std::vector<shade_result> shades;
};
// illuminate_fragment for each fragment of [first, last): the same results and counts, the lights
// of consecutive fragments of one material and one specular flag shaded together
// (illumination_algorithm::shade_batch), the lights then accumulated per fragment.
void illuminate_fragments(illumination_bank& bank, fragment* first, fragment* last, shading_batch& s);

// The operations illuminate_fragment counts for the fragments [first, last) (fragments or their
// fragment_timing records), without computing: for fragments shaded ahead by other threads
// (model/render/block_shading.h): each algorithm's path tallies (model/datapath.h, path_tally).
// Rotations: rotation_algorithm::count_calls of rotations_of.
template <class Record>
void count_illumination(illumination_bank& bank, const Record* first, const Record* last) {
    for (; first != last; ++first)  // shade per light, accumulate per light after the first
        bank.for_object(first->object).count_calls(first->specular, first->light_count, first->light_count - 1u);
}

// The bump vector of a fragment in N's spherical frame: the texel as sampled (tangent frame),
// turned by the fragment's twist when `twist_correction` (E7), taken as it is otherwise.
inline polar bump_vector_in_reference_frame(const polar& texel, const fragment& f, bool twist_correction) {
    return twist_correction ? tangent_to_spherical_frame(texel, f.twist, f.handedness) : texel;
}

// round(clamp(I * c / 255) * 255) per color channel; alpha kept.
rgba8 modulate(const rgba8& color, double intensity);

}  // namespace bumpsim
