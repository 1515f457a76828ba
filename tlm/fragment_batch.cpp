#include "tlm/fragment_batch.h"
#include "model/errors.h"

#include <systemc>

namespace bumpsim {

fragment_batch& batch_of(tlm::tlm_generic_payload& payload) {
    batch_extension* e = nullptr;
    payload.get_extension(e);
    if (!e || !e->batch) throw model_bug("payload without a fragment batch");
    return *e->batch;
}

batch_pool::~batch_pool() {
    for (auto& s : all_) {
        batch_extension* e = nullptr;
        s->payload.get_extension(e);
        if (e) {
            s->payload.clear_extension(e);
            delete e;
        }
    }
}

tlm::tlm_generic_payload& batch_pool::acquire() {
    if (free_.empty()) {
        all_.push_back(std::make_unique<slot>(this));
        slot* s = all_.back().get();
        s->batch.fragments.reserve(reserve_);
        s->batch.timing.reserve(reserve_);
        auto* e = new batch_extension;
        e->batch = &s->batch;
        s->payload.set_extension(e);
        free_.push_back(s);
    }
    slot* s = free_.back();
    free_.pop_back();
    s->batch.fragments.clear();
    s->batch.timing.clear();
    s->batch.completed = 0;
    s->payload.set_command(tlm::TLM_WRITE_COMMAND);
    s->payload.set_address(0);
    s->payload.set_data_ptr(nullptr);
    s->payload.set_data_length(0);
    s->payload.set_streaming_width(0);
    s->payload.set_byte_enable_ptr(nullptr);
    s->payload.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    s->payload.acquire();
    return s->payload;
}

void batch_pool::free(tlm::tlm_generic_payload* payload) {
    for (auto& s : all_)
        if (&s->payload == payload) {
            free_.push_back(s.get());
            return;
        }
    throw model_bug("payload returned to the wrong pool");
}

}  // namespace bumpsim
