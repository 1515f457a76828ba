// A tap on the fragments leaving the illumination unit: every batch, once shaded (N', L', H',
// intensity and pixel filled in), before its pixels are written. `bumpsim run --fragments-csv`
// uses it (traces/fragment_csv.h). Off, the unit holds a null pointer: one check per batch.
// A tap only reads; it must not change the batch or count anything the report holds.
#pragma once

#include "tlm/fragment_batch.h"

namespace bumpsim {

class fragment_tap {
public:
    virtual ~fragment_tap() = default;
    virtual void shaded(const fragment_batch& batch) = 0;
};

}  // namespace bumpsim
