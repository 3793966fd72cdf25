#include "junction/problems/lattice/Solve.h"

#include "junction/planners/scenario/PlanningError.h"

#include <limits>
#include <mutex>

namespace junction::problems
{
    using namespace planners;

    namespace
    {
        /** The lattice problem behind the evaluation boundary: refuses evaluations once `stop` says
            so (as a spent budget, so the optimizer ends normally) and keeps the plan of the best
            feasible evaluation, so that no evaluation has to be run twice. */
        class PlanKeepingProblem : public Problem
        {
        public:
            PlanKeepingProblem(const LatticeRoadmapProblem &problem, const std::function<bool()> &stop)
              : problem_(problem)
              , stop_(stop)
            {
            }

            std::string name() const override
            {
                return problem_.name();
            }
            const Bounds &bounds() const override
            {
                return problem_.bounds();
            }
            ThreadSafety threadSafety() const override
            {
                return ThreadSafety::Constant; // the best plan is guarded by a mutex
            }
            Evaluation evaluate(std::span<const double> x) const override
            {
                if (stop_ && stop_())
                    throw BudgetExhausted(problem_.name() + ": stopped");
                LatticePlan plan = problem_.plan(x);
                Evaluation e = problem_.grade(plan);
                if (e.feasible)
                {
                    const std::lock_guard<std::mutex> lock(mutex_);
                    if (e.cost < bestCost_)
                    {
                        bestCost_ = e.cost;
                        best_ = std::move(plan);
                    }
                }
                return e;
            }

            LatticePlan takeBest()
            {
                return std::move(best_);
            }

        private:
            const LatticeRoadmapProblem &problem_;
            const std::function<bool()> &stop_;
            mutable std::mutex mutex_;
            mutable double bestCost_ = std::numeric_limits<double>::infinity();
            mutable LatticePlan best_;
        };
    } // namespace

    Solution solutionOf(const LatticeRoadmapProblem &problem, const LatticePlan &plan, std::span<const double> x,
                        std::map<std::string, double> metrics, nlohmann::json extra)
    {
        Solution solution;
        solution.scenario = problem.planner().scenario();
        solution.feasible = true;
        solution.cost = plan.cost;
        solution.x.assign(x.begin(), x.end());
        solution.robots = plan.trajectories;
        solution.seeds = {{"run", problem.runSeed()}, {"planner", problem.plannerSeed(x)}};
        solution.metrics = std::move(metrics);
        solution.extra = std::move(extra);
        solution.extra["problem"] = problem.name();
        const Objective &objective = problem.planner().settings().objective;
        if (objective.timed()) // absent: the sum of lengths, as in files written before objectives
            solution.extra["objective"] = {
                {"name", objective.name()}, {"w", objective.weight}, {"free_flow", plan.freeFlow}};
        return solution;
    }

    SolveResult solve(LatticeRoadmapProblem &problem, const Optimizer &optimizer, const SolveSettings &settings)
    {
        problem.setRunSeed(settings.seed);
        PlanKeepingProblem keeping(problem, settings.stop);
        ObservedProblem observed(keeping, settings.budget);
        observed.setTimeLimit(settings.timeLimit);
        if (settings.listener)
            observed.setListener(settings.listener);
        Rng rng(settings.seed);

        SolveResult out;
        out.optimization = optimizer.minimize(observed, rng);
        out.trace = observed.trace();
        out.seconds = observed.elapsedSeconds();
        out.stoppedByTimeLimit = observed.stoppedByTimeLimit();
        if (observed.hasBest())
            out.metrics = observed.best().metrics;
        if (!out.optimization.feasible)
            return out;

        out.plan = keeping.takeBest();
        problem.planner().tightenFinalRuns(out.plan); // time objectives only; metrics stay the evaluation's
        out.solution = solutionOf(problem, out.plan, out.optimization.x, out.metrics, settings.extra);
        out.solution.extra["evaluations"] = out.optimization.evaluations;
        if (out.stoppedByTimeLimit)
            out.solution.extra["stopped"] = "time_limit";
        const Solution &solution = out.solution;
        // Every solution handed out has passed the validator, read back from its own JSON.
        out.solutionText = solutionToJson(solution).dump(1) + "\n";
        out.check = validateSolution(solutionFromJson(nlohmann::json::parse(out.solutionText), "solution.json"));
        if (!out.check.valid)
            throw PlanningError("the solution failed validation: " + out.check.reason);
        out.feasible = true;
        return out;
    }
} // namespace junction::problems
