// Fragment batches on the pipeline's sockets: a tlm_generic_payload (command write, no data
// bytes) carrying a batch_extension that points to the batch. Payloads and their batches come
// from a pool with a memory manager (STYLE.md 8): none is allocated per batch.
#pragma once

#include "model/render/fragment.h"
#include "model/render/raster.h"

#include <tlm>

#include <memory>
#include <vector>

namespace bumpsim {

struct fragment_batch {
    int block = 0;        // the rasterizer's block index
    raster_block region;  // its pixels
    std::vector<fragment> fragments;
};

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
