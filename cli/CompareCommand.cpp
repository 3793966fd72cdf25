#include "Commands.h"
#include "Progress.h"
#include "junction/framework/Spec.h"
#include "junction/planners/Comparison.h"
#include "junction/planners/PlannerRegistry.h"
#include "junction/planners/ReferencePlanner.h"

#include <iostream>
#include <memory>
#include <ompl/util/Console.h>
#include <sstream>

namespace junction::cli
{
    namespace
    {
        struct CompareOptions
        {
            std::vector<std::string> scenarios;
            std::string planners = "dRRT*,RADES+dRRT*,RRTConnect,RRTstar,PP";
            double time = 10.0;
            unsigned int runs = 5;
            std::string out;
            std::uint64_t seed = 1;
            bool simplify = false;
            double maxStep = planners::defaultMaxStep;
            double goalTolerance = 0.1;
            double memory = 4096.0;
            bool listPlanners = false;
            std::size_t jobs = 1;
            double timeLimit = 0.0; // seconds of the whole comparison; 0 is none
        };

        std::string formatted(double seconds)
        {
            std::ostringstream out;
            out << seconds;
            return out.str();
        }

        std::string commandLine(const CompareOptions &o)
        {
            std::ostringstream out;
            out << "junction compare --scenario ";
            for (std::size_t k = 0; k < o.scenarios.size(); ++k)
                out << (k ? "," : "") << o.scenarios[k];
            out << " --planners '" << o.planners << "' --time " << o.time << " --runs " << o.runs << " --seed "
                << o.seed;
            if (o.simplify)
                out << " --simplify";
            if (o.maxStep != planners::defaultMaxStep)
                out << " --max-step " << o.maxStep;
            if (o.goalTolerance != 0.1)
                out << " --goal-tolerance " << o.goalTolerance;
            if (o.jobs != 1)
                out << " --jobs " << o.jobs;
            out << " --out " << o.out;
            return out.str();
        }

        void run(const CompareOptions &o, Context &context)
        {
            if (o.listPlanners)
            {
                std::cout << listing(context.planners, false);
                return;
            }
            if (o.scenarios.empty())
                throw UsageError("compare: --scenario is required");
            if (o.out.empty())
                throw UsageError("compare: --out is required");
            if (o.timeLimit > 0.0 && o.timeLimit < o.time)
                throw UsageError("compare: --time-limit " + formatted(o.timeLimit) +
                                 " is shorter than one run (--time " + formatted(o.time) + ")");
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

            planners::ComparisonSettings settings;
            settings.planners = splitSpecList(o.planners);
            settings.timeLimit = o.time;
            settings.runs = o.runs;
            settings.memoryLimit = o.memory;
            settings.simplify = o.simplify;
            settings.seed = o.seed;
            settings.problem.maxStep = o.maxStep;
            settings.problem.goalTolerance = o.goalTolerance;
            std::vector<planners::Scenario> scenarios;
            for (const std::string &name : o.scenarios)
                scenarios.push_back(planners::resolveScenario(name, planners::referencePlanner()));

            std::cout << "compare: " << scenarios.size() << " scenario" << (scenarios.size() == 1 ? "" : "s") << " x "
                      << settings.planners.size() << " planners x " << o.runs << " runs, at most " << o.time
                      << " s each" << std::endl;
            planners::ComparisonCells cells(std::move(scenarios), settings, context.planners, &context.optimizers,
                                            o.out);
            planners::ComparisonRunOptions options;
            options.jobs = o.jobs;
            options.command = commandLine(o);
            options.machine = loadAverageText();
            options.timeLimit = o.timeLimit;
            Progress progress("compare", cells.size());
            options.progress = [&](std::size_t done, std::size_t, const std::string &current)
            { progress.update(done, current); };
            const planners::ComparisonSummary done = planners::runComparison(cells, options);
            progress.finish();
            std::cout << done.report;
            if (done.notStarted > 0)
                std::cout << "stopped by --time-limit " << o.timeLimit << " s: " << done.notStarted << " of "
                          << done.cells << " runs not started; run the same command to add them" << std::endl;
            if (done.skipped > 0)
                std::cout << "resumed: " << done.skipped << " of " << done.cells << " runs were already in " << o.out
                          << "/results.jsonl" << std::endl;
            std::cout << "wrote " << o.out << "/{report.md,runs.csv} and one OMPL benchmark log per scenario"
                      << std::endl;
        }
    } // namespace

    Command addCompareCommand(CLI::App &app, Context &context)
    {
        auto *cmd = app.add_subcommand("compare", "Benchmark Junction's planners against OMPL's on the same scenarios "
                                                  "(ompl::tools::Benchmark, independent validation)");
        auto o = std::make_shared<CompareOptions>();
        cmd->add_option("--scenario", o->scenarios, "built-in scenario names or scenario files (comma list)")
            ->delimiter(',');
        cmd->add_option("--planners", o->planners,
                        "planner specs, comma separated, e.g. 'RRTstar:range=5,goal_bias=0.1,PP' (an item with = "
                        "and no : continues the spec before it); see --list-planners")
            ->capture_default_str();
        cmd->add_option("--time", o->time, "time limit per run (s)")->capture_default_str()->check(positiveNumber());
        cmd->add_option("--runs", o->runs, "runs per planner and scenario")
            ->capture_default_str()
            ->check(positiveInteger());
        cmd->add_option("--out", o->out,
                        "output folder: results.jsonl (one record per run; a re-run resumes), <scenario>.log (OMPL "
                        "benchmark log), runs.csv, report.md")
            ->check(outputFolder());
        cmd->add_option("--seed", o->seed, "seed of OMPL's generator (per run) and of Junction's planners")
            ->capture_default_str();
        cmd->add_flag("--simplify", o->simplify, "simplify every returned path with OMPL's PathSimplifier first");
        cmd->add_option("--max-step", o->maxStep, "resolution of the conservative motion checks")
            ->capture_default_str()
            ->check(positiveNumber());
        cmd->add_option("--goal-tolerance", o->goalTolerance,
                        "per-robot goal tolerance (paths are completed to the goals)")
            ->capture_default_str()
            ->check(nonNegativeNumber());
        cmd->add_option("--memory", o->memory, "memory limit per run (MB)")
            ->capture_default_str()
            ->check(positiveNumber());
        cmd->add_option("--jobs", o->jobs,
                        "runs at a time; runs are timed, so more than one shares the cores between them")
            ->capture_default_str()
            ->check(positiveInteger());
        cmd->add_option("--time-limit", o->timeLimit,
                        "wall time of the whole comparison (s): a run starts only when its --time ends before this "
                        "limit; the report covers the runs made, and the same command adds the others")
            ->check(positiveNumber());
        cmd->add_flag("--list-planners", o->listPlanners, "list the planner names and exit");
        return [cmd, o, &context]
        {
            if (*cmd)
                run(*o, context);
        };
    }
} // namespace junction::cli
