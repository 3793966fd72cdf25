#pragma once
// Timing of single f(x) evaluations of the lattice problem (lattices, dRRT*, trajectories and
// validator), on the calling thread: what `junction bench-eval` prints and `junction bench scale`
// puts beside its runs.

#include "Context.h"

#include <cstddef>
#include <cstdint>
#include <memory>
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

    /** The evaluations of lattice:scenario="<scenario>"[,<problemParams>] at the points given, one
        at a time: runs of several problems on one scenario can take turns (bench-eval's --problem
        given more than once), each seeing the same points in the same order. Throws UsageError for a
        spec that is not a lattice problem. */
    class EvaluationRun
    {
    public:
        EvaluationRun(Context &context, const std::string &scenario, const std::string &problemParams,
                      const EvaluationPoints &points);
        ~EvaluationRun();
        EvaluationRun(EvaluationRun &&) noexcept;

        /** Times the next evaluation, appending its samples. */
        void timeNext();
        const EvaluationTimes &times() const
        {
            return times_;
        }

    private:
        struct State;
        std::unique_ptr<State> state_;
        EvaluationTimes times_;
    };

    /** `evaluations` evaluations of one EvaluationRun; `progressLabel` names the progress line on
        stderr (none when empty). */
    EvaluationTimes timeEvaluations(Context &context, const std::string &scenario, const std::string &problemParams,
                                    std::size_t evaluations, const EvaluationPoints &points,
                                    const std::string &progressLabel);

    /** Quantile q of the samples, linear interpolation (the samples must not be empty). */
    double quantileOf(std::vector<double> samples, double q);
} // namespace junction::cli
