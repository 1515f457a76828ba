// The model-bug failure kind lives with the other one in model/errors.h.
#pragma once

#include "model/errors.h"
