#pragma once
// Timing of single f(x) evaluations of the lattice problem (lattices, dRRT*, trajectories and
// validator), on the calling thread: what `junction bench-eval` prints and `junction bench scale`
// puts beside its runs.

#include "Context.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace junction::cli
{
    struct EvaluationPoints
    {
        std::string points = "fixed"; // fixed: every robot at (base, height); random: uniform in the bounds
        double base = 3.0;
        double height = 1.5;
        std::uint64_t seed = 1; // run seed of the problem and of the random points
    };

    /** One sample per evaluation, in seconds (cpu: thread time; the others wall time). */
    struct EvaluationTimes
    {
        std::size_t robots = 0;
        std::vector<double> cpu, wall, lattice, search, validation, iterations;
        std::size_t feasible = 0;
        std::size_t rejected = 0; // plans the validator refused
    };

    /** Runs `evaluations` evaluations of lattice:scenario="<scenario>"[,<problemParams>] at the
        points given; `progressLabel` names the progress line on stderr (none when empty). Throws
        UsageError for a spec that is not a lattice problem. */
    EvaluationTimes timeEvaluations(Context &context, const std::string &scenario, const std::string &problemParams,
                                    std::size_t evaluations, const EvaluationPoints &points,
                                    const std::string &progressLabel);

    /** Quantile q of the samples, linear interpolation (the samples must not be empty). */
    double quantileOf(std::vector<double> samples, double q);
} // namespace junction::cli
