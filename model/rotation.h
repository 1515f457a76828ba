// Vector rotation into the reference (tangent) space of a normal N: one interface, several
// implementations (the paper's, an exact angular one, SGI/Peercy's Cartesian one, and a
// double-precision reference).
//
// Reference frame: unless a tangent is given, the frame the paper's two turns imply:
// x' = e_theta(N), y' = e_phi(N), z' = N (rotate about z by -phi_N, then about y by -theta_N).
// With a tangent T, x' = T made orthogonal to N and y' = N x T (Cartesian and reference only;
// the angular algorithms always use N's spherical frame, see docs/errata.md, E7).
#pragma once

#include "model/datapath.h"
#include "model/numeric/polar.h"
#include "tables/table_set.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace bumpsim {

class rotation_algorithm {
public:
    explicit rotation_algorithm(const numeric_config& config) : tables_(config) {}
    virtual ~rotation_algorithm() = default;
    rotation_algorithm(const rotation_algorithm&) = delete;
    rotation_algorithm& operator=(const rotation_algorithm&) = delete;

    virtual const char* name() const = 0;
    // A rotated into the reference space of n. `tangent` may be null. Never NaN or Inf:
    // phi in [0, 2 pi), theta in [0, pi]. Adds path_counts() to counts().
    polar rotate(const polar& a, const polar& n, const polar* tangent = nullptr) {
        const polar r = compute(a, n, tangent, nullptr);
        tally_.add(only_path);
        return r;
    }
    // L and H about the same normal (a fragment's two vectors of one light): {rotate(l, n),
    // rotate(h, n)}, the same results and counts, with n entering the unit once for both (the
    // angular algorithms convert its angles to words once).
    std::pair<polar, polar> rotate_pair(const polar& l, const polar& h, const polar& n) {
        const std::pair<polar, polar> r = compute_pair(l, h, n);
        tally_.add(only_path, 2);
        return r;
    }
    // Counts `calls` rotations that were computed elsewhere on this one's behalf (by the threads
    // that shade ahead, model/render/block_shading.h): the counts of as many rotate() calls.
    void count_calls(uint64_t calls) { tally_.add(only_path, calls); }
    // The same result, counting each operation as it is performed into `each` (counts() is
    // left alone): what the path table is checked against (tests/core/test_counts.cpp).
    polar rotate_counting_each_op(const polar& a, const polar& n, const polar* tangent, op_counts& each) {
        return compute(a, n, tangent, &each);
    }
    // The operations of one call: the algorithms have one path, the same for every input.
    const op_counts& path_counts() const { return path_counts_; }

    // Operations performed by all calls so far.
    const op_counts& counts() const {
        fold_calls();
        return counts_;
    }
    void reset_counts() {
        tally_.clear();
        counts_ = {};
        tables_.reset_accesses();
    }
    // The tables, their access counters up to date.
    const table_set& tables() const {
        fold_calls();
        return tables_;
    }

protected:
    // The algorithm itself; `each` non-null counts every operation into it.
    virtual polar compute(const polar& a, const polar& n, const polar* tangent, op_counts* each) = 0;
    // rotate_pair's computation (not counted here): two compute() calls unless an algorithm
    // shares the normal's input words.
    virtual std::pair<polar, polar> compute_pair(const polar& a, const polar& b, const polar& n) {
        const polar ra = compute(a, n, nullptr, nullptr);
        return {ra, compute(b, n, nullptr, nullptr)};
    }

    table_set tables_;
    op_counts path_counts_;  // set by each implementation's constructor

private:
    enum : size_t { only_path };  // a rotation has one path (path_counts_)
    void fold_calls() const { tally_.fold({&path_counts_}, counts_, tables_); }
    mutable path_tally<1> tally_;  // calls not yet in counts_ and the tables' counters
    mutable op_counts counts_;
};

// Options for study: reproduce an erratum of the paper as printed (docs/errata.md).
struct rotation_options {
    bool printed_e1_halves = false;  // paper: X = (thA + dphi) / 2, Y = (thA - dphi) / 2 (eq. 6)
};

// The names `make_rotation` accepts, in presentation order.
const std::vector<std::string>& rotation_algorithm_names();
// Throws model_bug for an unknown name (the callers take names from the lists above).
std::unique_ptr<rotation_algorithm> make_rotation(const std::string& name,
                                                  const numeric_config& config,
                                                  const rotation_options& options = {});

// The reference frame of n (see above), as rows: x', y', z'. Shared by the Cartesian and
// reference algorithms.
struct reference_frame {
    glm::dvec3 t, b, n;
};
reference_frame frame_of(const polar& n, const polar* tangent);

}  // namespace bumpsim
