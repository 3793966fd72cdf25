#include "junction/planners/Comparison.h"

#include "junction/framework/Rng.h"
#include "junction/planners/PrioritizedPlanner.h"
#include "junction/planners/scenario/PlanningError.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <ompl/tools/benchmark/Benchmark.h>
#include <set>
#include <sstream>
#include <stdexcept>

namespace junction::planners
{
    namespace ob = ompl::base;
    namespace ot = ompl::tools;

    namespace
    {
        double number(const ot::Benchmark::RunProperties &run, const std::string &key, double fallback)
        {
            const auto it = run.find(key);
            if (it == run.end() || it->second.empty())
                return fallback;
            return std::strtod(it->second.c_str(), nullptr);
        }

        bool flag(const ot::Benchmark::RunProperties &run, const std::string &key)
        {
            const auto it = run.find(key);
            return it != run.end() && (it->second == "1" || it->second == "true");
        }

        /** The first progress sample with a finite best cost, if the planner reports one (BIT*, ABIT*
            and AIT* call it "best cost DOUBLE"). */
        double firstFiniteCost(const ot::Benchmark::RunProgressData &progress)
        {
            for (const auto &sample : progress)
            {
                auto cost = sample.find("best cost REAL");
                if (cost == sample.end())
                    cost = sample.find("best cost DOUBLE");
                const auto time = sample.find("time REAL");
                if (cost != sample.end() && time != sample.end() &&
                    std::isfinite(std::strtod(cost->second.c_str(), nullptr)))
                    return std::strtod(time->second.c_str(), nullptr);
            }
            return std::numeric_limits<double>::quiet_NaN();
        }

        std::string text(double v)
        {
            std::ostringstream out;
            out.precision(10);
            out << v;
            return out.str();
        }
    } // namespace

    ComparisonResult runComparison(const Scenario &scenario, const ComparisonSettings &settings,
                                   const PlannerRegistry &registry, const Registry<Optimizer> *optimizers,
                                   const ComparisonProgress &progress)
    {
        if (settings.planners.empty())
            throw PlanningError("compare: no planners given");
        if (!(settings.timeLimit > 0.0))
            throw PlanningError("compare: the time limit must be positive");
        if (settings.runs == 0)
            throw PlanningError("compare: at least one run per planner");
        CentralizedProblem problem(scenario, settings.problem);
        const PlannerContext context{&problem, optimizers};
        std::vector<ob::PlannerPtr> planners;
        std::set<std::string> names;
        for (const std::string &spec : settings.planners)
        {
            planners.push_back(allocatePlanner(registry, spec, context));
            if (!names.insert(planners.back()->getName()).second)
                throw PlanningError("compare: planner '" + planners.back()->getName() +
                                    "' is given twice; runs of one name would be merged");
        }

        ot::Benchmark benchmark(problem.setup(), scenario.name);
        benchmark.addExperimentParameter("robots", "INTEGER", std::to_string(scenario.robots.size()));
        benchmark.addExperimentParameter("max_step", "REAL", text(settings.problem.maxStep));
        benchmark.addExperimentParameter("goal_tolerance", "REAL", text(settings.problem.goalTolerance));
        benchmark.addExperimentParameter("simplify", "BOOLEAN", settings.simplify ? "1" : "0");
        benchmark.addExperimentParameter("junction_seed", "INTEGER", std::to_string(settings.seed));
        for (const auto &p : planners)
            benchmark.addPlanner(p);
        problem.setup().setPlanner(planners.front()); // else SimpleSetup::setup allocates a default one

        std::map<const ob::Planner *, unsigned int> runIndex;
        std::map<const ob::Planner *, std::vector<std::string>> notes;
        std::size_t done = 0;
        const std::size_t total = planners.size() * settings.runs;
        benchmark.setPreRunEvent(
            [&](const ob::PlannerPtr &planner)
            {
                const unsigned int run = runIndex[planner.get()]++;
                seedPlanner(*planner, deriveSeed(settings.seed, {hashName(planner->getName()), run}));
                if (progress)
                    progress(planner->getName(), run, done, total);
                ++done;
            });
        benchmark.setPostRunEvent(
            [&](const ob::PlannerPtr &planner, ot::Benchmark::RunProperties &run)
            {
                std::string note;
                bool validated = false;
                ompl::geometric::SimpleSetup &setup = problem.setup();
                if (setup.haveExactSolutionPath())
                {
                    const PathCheck check = checkCompositePath(problem, setup.getSolutionPath());
                    validated = check.validated;
                    note = check.reason;
                    if (validated)
                    {
                        run["sum path length REAL"] = text(check.sumLength);
                        run["makespan REAL"] = text(check.makespan);
                        run["waits INTEGER"] = std::to_string(check.waits);
                    }
                }
                else if (setup.haveSolutionPath())
                    note = "approximate solution only";
                else if (const auto *pp = dynamic_cast<const PrioritizedPlanner *>(planner.get()))
                    note = pp->failure();
                run["validated BOOLEAN"] = std::to_string(validated ? 1 : 0);
                notes[planner.get()].push_back(note);
            });

        const auto started = std::chrono::steady_clock::now();
        const ot::Benchmark::Request request(settings.timeLimit, settings.memoryLimit, settings.runs, progressInterval,
                                             false, false, settings.simplify);
        benchmark.benchmark(request);
        ComparisonResult result;
        result.scenario = scenario.name;
        result.robots = scenario.robots.size();
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        std::ostringstream log;
        benchmark.saveResultsToStream(log);
        result.log = log.str();

        const ot::Benchmark::CompleteExperiment &experiment = benchmark.getRecordedExperimentData();
        for (std::size_t i = 0; i < planners.size() && i < experiment.planners.size(); ++i)
        {
            const ot::Benchmark::PlannerExperiment &pe = experiment.planners[i];
            const std::vector<std::string> &plannerNotes = notes[planners[i].get()];
            for (std::size_t j = 0; j < pe.runs.size(); ++j)
            {
                const auto &run = pe.runs[j];
                RunRecord r;
                r.scenario = scenario.name;
                r.robots = scenario.robots.size();
                r.planner = planners[i]->getName();
                r.run = static_cast<unsigned int>(j);
                const auto status = static_cast<ob::PlannerStatus::StatusType>(number(run, "status ENUM", 0.0));
                r.status = ob::PlannerStatus(status).asString();
                r.solved = flag(run, "solved BOOLEAN");
                r.validated = flag(run, "validated BOOLEAN");
                r.time = number(run, "time REAL", 0.0);
                r.firstSolution = std::numeric_limits<double>::quiet_NaN();
                if (r.solved)
                {
                    const double first = j < pe.runsProgressData.size() ? firstFiniteCost(pe.runsProgressData[j])
                                                                        : std::numeric_limits<double>::quiet_NaN();
                    r.firstSolution = std::isnan(first) ? r.time : std::min(first, r.time);
                }
                r.sumLength = number(run, "sum path length REAL", std::numeric_limits<double>::quiet_NaN());
                r.makespan = number(run, "makespan REAL", std::numeric_limits<double>::quiet_NaN());
                r.waits = static_cast<std::size_t>(number(run, "waits INTEGER", 0.0));
                r.note = j < plannerNotes.size() ? plannerNotes[j] : std::string();
                result.runs.push_back(std::move(r));
            }
        }
        return result;
    }
} // namespace junction::planners
