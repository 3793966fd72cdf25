#include "EvaluationTiming.h"

#include "Progress.h"
#include "junction/framework/Rng.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <optional>

namespace junction::cli
{
    namespace
    {
        /** CPU time of the calling thread: what "one core" measures on a shared machine. */
        double threadSeconds()
        {
            timespec t{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
            return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
        }
    } // namespace

    double quantileOf(std::vector<double> v, double q)
    {
        std::sort(v.begin(), v.end());
        const double pos = q * double(v.size() - 1);
        const auto lo = static_cast<std::size_t>(pos);
        const std::size_t hi = std::min(lo + 1, v.size() - 1);
        return v[lo] + (pos - double(lo)) * (v[hi] - v[lo]);
    }

    EvaluationTimes timeEvaluations(Context &context, const std::string &scenario, const std::string &problemParams,
                                    std::size_t evaluations, const EvaluationPoints &o,
                                    const std::string &progressLabel)
    {
        const std::string spec =
            "lattice:scenario=\"" + scenario + "\"" + (problemParams.empty() ? "" : "," + problemParams);
        const auto created = context.problems.create(spec);
        auto *problem = dynamic_cast<problems::LatticeRoadmapProblem *>(created.get());
        if (problem == nullptr)
            throw UsageError(spec + " is not a lattice problem");
        problem->setRunSeed(o.seed);
        const Bounds &bounds = problem->bounds();
        Rng rng(deriveSeed(o.seed, {hashName(scenario)}));
        EvaluationTimes times;
        times.robots = bounds.dimension() / 2;
        std::optional<Progress> progress;
        if (!progressLabel.empty())
            progress.emplace(progressLabel, evaluations);
        for (std::size_t k = 0; k < evaluations; ++k)
        {
            std::vector<double> x(bounds.dimension());
            for (std::size_t d = 0; d < x.size(); ++d)
                x[d] = o.points == "random" ? rng.uniform(bounds.lower[d], bounds.upper[d])
                                            : (d % 2 == 0 ? o.base : o.height);
            const auto start = std::chrono::steady_clock::now();
            const double cpuStart = threadSeconds();
            const problems::LatticePlan plan = problem->plan(x);
            const Evaluation e = problem->grade(plan);
            times.cpu.push_back(threadSeconds() - cpuStart);
            times.wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
            times.lattice.push_back(plan.latticeSeconds);
            times.search.push_back(plan.searchSeconds);
            times.validation.push_back(plan.validationSeconds);
            times.iterations.push_back(plan.iterations);
            times.feasible += e.feasible ? 1 : 0;
            times.rejected += e.metrics.at("validator_rejected") > 0.0 ? 1 : 0;
            if (progress)
                progress->update(k + 1);
        }
        if (progress)
            progress->finish();
        return times;
    }
} // namespace junction::cli
