#pragma once

#include "junction/framework/Optimizer.h"
#include "junction/framework/Registry.h"

namespace junction
{
    /** Adds every built-in optimizer. Explicit, because self-registering statics in a library
        can be dropped by the linker. */
    void registerBuiltinOptimizers(Registry<Optimizer> &registry);
} // namespace junction
