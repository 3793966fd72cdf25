#pragma once

#include "junction/framework/Problem.h"
#include "junction/framework/Registry.h"

namespace junction
{
    /** Adds the analytic test problems (sphere, ellipsoid, rosenbrock, rastrigin, ackley, griewank). */
    void registerBuiltinProblems(Registry<Problem> &registry);
} // namespace junction
