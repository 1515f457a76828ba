// Fragment batches on the pipeline's sockets: a tlm_generic_payload (command write, no data
// bytes) carrying a batch_extension that points to the batch. Payloads and their batches come
// from a pool with a memory manager (STYLE.md 8): none is allocated per batch.
//
// The batch sockets have their own protocol types (batch_protocol_types), so that binding a
// batch socket to a memory's (base protocol) socket does not compile. The delay a unit returns
// from b_transport follows the base protocol's meaning for a blocking call: the time the target
// accepted the batch (it entered the unit's input FIFO); when the batch's last pixel is written
// travels in the batch (`completed`).
#pragma once

#include "model/render/fragment.h"
#include "model/render/raster.h"

#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <cstdint>

#include <memory>
#include <type_traits>
#include <vector>

namespace bumpsim {

struct fragment_batch {
    int block = 0;        // the rasterizer's block index
    raster_block region;  // its pixels
    std::vector<fragment> fragments;  // empty when timing_only
    uint64_t completed = 0;  // cycle its last pixel write completed (set by the IU)
    // The fragments arrive shaded (threads ran the functional work ahead, model/render/
    // block_shading.h): the units only time and count them.
    bool shaded_ahead = false;
    // They arrive as the fields the units' timing reads only (fragment_timing, model/render/
    // fragment.h), in `timing`; `fragments` stays empty.
    bool timing_only = false;
    std::vector<fragment_timing> timing;

    size_t size() const { return timing_only ? timing.size() : fragments.size(); }
};

// `visit(first, n)` on the batch's fragments as they came: whole (fragment*) or timing records
// (fragment_timing*). The fields a unit's timing reads have the same names in both, so one text
// (a generic lambda) times either; both calls must return the same type.
template <class Batch, class Visit>
decltype(auto) visit_records(Batch& batch, Visit&& visit) {
    if (batch.timing_only) return visit(batch.timing.data(), batch.timing.size());
    return visit(batch.fragments.data(), batch.fragments.size());
}

// Whether a record visit_records hands over is a whole fragment (else a fragment_timing).
template <class Record>
constexpr bool is_whole_fragment = std::is_same_v<std::remove_cv_t<Record>, fragment>;

// The fragment-batch protocol: the generic payload and phases, but a type of its own.
struct batch_protocol_types {
    using tlm_payload_type = tlm::tlm_generic_payload;
    using tlm_phase_type = tlm::tlm_phase;
};
using batch_initiator_socket = tlm::tlm_initiator_socket<32, batch_protocol_types>;
template <typename Module>
using batch_out_socket = tlm_utils::simple_initiator_socket<Module, 32, batch_protocol_types>;
template <typename Module>
using batch_in_socket = tlm_utils::simple_target_socket<Module, 32, batch_protocol_types>;

class batch_extension : public tlm::tlm_extension<batch_extension> {
public:
    fragment_batch* batch = nullptr;

    tlm::tlm_extension_base* clone() const override {
        auto* e = new batch_extension;
        e->batch = batch;
        return e;
    }
    void copy_from(const tlm::tlm_extension_base& other) override {
        batch = static_cast<const batch_extension&>(other).batch;
    }
};

// The batch a payload carries; a payload without one is a model_bug.
fragment_batch& batch_of(tlm::tlm_generic_payload& payload);

class batch_pool : public tlm::tlm_mm_interface {
public:
    explicit batch_pool(size_t reserve_fragments = 64) : reserve_(reserve_fragments) {}
    ~batch_pool() override;

    // A payload (reference count 1) with an empty batch attached.
    tlm::tlm_generic_payload& acquire();
    void free(tlm::tlm_generic_payload* payload) override;

    size_t allocated() const { return all_.size(); }

private:
    struct slot {
        tlm::tlm_generic_payload payload;
        fragment_batch batch;
        explicit slot(tlm::tlm_mm_interface* mm) : payload(mm) {}
    };
    size_t reserve_;
    std::vector<std::unique_ptr<slot>> all_;
    std::vector<slot*> free_;
};

}  // namespace bumpsim
