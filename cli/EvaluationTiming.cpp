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

    struct EvaluationRun::State
    {
        std::shared_ptr<Problem> created;
        problems::LatticeRoadmapProblem *problem = nullptr;
        EvaluationPoints points;
        Rng rng;
    };

    EvaluationRun::EvaluationRun(Context &context, const std::string &scenario, const std::string &problemParams,
                                 const EvaluationPoints &points)
    {
        const std::string spec =
            "lattice:scenario=\"" + scenario + "\"" + (problemParams.empty() ? "" : "," + problemParams);
        auto created = context.problems.create(spec);
        auto *problem = dynamic_cast<problems::LatticeRoadmapProblem *>(created.get());
        if (problem == nullptr)
            throw UsageError(spec + " is not a lattice problem");
        problem->setRunSeed(points.seed);
        state_ = std::make_unique<State>(
            State{std::move(created), problem, points, Rng(deriveSeed(points.seed, {hashName(scenario)}))});
        times_.robots = problem->bounds().dimension() / 2;
    }

    EvaluationRun::~EvaluationRun() = default;
    EvaluationRun::EvaluationRun(EvaluationRun &&) noexcept = default;

    void EvaluationRun::timeNext()
    {
        State &s = *state_;
        const Bounds &bounds = s.problem->bounds();
        std::vector<double> x(bounds.dimension());
        for (std::size_t d = 0; d < x.size(); ++d)
            x[d] = s.points.points == "random" ? s.rng.uniform(bounds.lower[d], bounds.upper[d])
                                               : (d % 2 == 0 ? s.points.base : s.points.height);
        const auto start = std::chrono::steady_clock::now();
        const double cpuStart = threadSeconds();
        const problems::LatticePlan plan = s.problem->plan(x);
        const Evaluation e = s.problem->grade(plan);
        times_.cpu.push_back(threadSeconds() - cpuStart);
        times_.wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        times_.lattice.push_back(plan.latticeSeconds);
        times_.search.push_back(plan.searchSeconds);
        times_.validation.push_back(plan.validationSeconds);
        times_.iterations.push_back(plan.iterations);
        times_.feasible += e.feasible ? 1 : 0;
        times_.rejected += e.metrics.at("validator_rejected") > 0.0 ? 1 : 0;
    }

    EvaluationTimes timeEvaluations(Context &context, const std::string &scenario, const std::string &problemParams,
                                    std::size_t evaluations, const EvaluationPoints &points,
                                    const std::string &progressLabel)
    {
        EvaluationRun run(context, scenario, problemParams, points);
        std::optional<Progress> progress;
        if (!progressLabel.empty())
            progress.emplace(progressLabel, evaluations);
        for (std::size_t k = 0; k < evaluations; ++k)
        {
            run.timeNext();
            if (progress)
                progress->update(k + 1);
        }
        if (progress)
            progress->finish();
        return run.times();
    }
} // namespace junction::cli
