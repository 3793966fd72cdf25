#include "Commands.h"
#include "Progress.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/Spec.h"
#include "junction/planners/Comparison.h"
#include "junction/planners/ComparisonReport.h"
#include "junction/planners/PlannerRegistry.h"
#include "junction/planners/ReferencePlanner.h"

#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <sstream>
#include <thread>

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
            double maxStep = 0.1;
            double goalTolerance = 0.1;
            double memory = 4096.0;
            bool listPlanners = false;
        };

        std::string loadAverage()
        {
            std::ifstream in("/proc/loadavg");
            double load = 0.0;
            if (!(in >> load))
                return {};
            std::ostringstream out;
            out << "load average " << std::fixed << std::setprecision(1) << load << " at the start on "
                << std::thread::hardware_concurrency() << " cores";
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
            if (o.maxStep != 0.1)
                out << " --max-step " << o.maxStep;
            if (o.goalTolerance != 0.1)
                out << " --goal-tolerance " << o.goalTolerance;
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
            // OMPL's generator must be seeded before any OMPL object draws from it.
            ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(o.seed));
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

            const std::string machine = loadAverage();
            const auto started = std::chrono::steady_clock::now();
            std::cout << "compare: " << scenarios.size() << " scenario" << (scenarios.size() == 1 ? "" : "s") << " x "
                      << settings.planners.size() << " planners x " << o.runs << " runs, at most " << o.time
                      << " s each" << std::endl;
            Progress progress("compare", scenarios.size() * settings.planners.size() * o.runs);
            std::vector<planners::RunRecord> runs;
            std::size_t before = 0;
            for (const planners::Scenario &scenario : scenarios)
            {
                const planners::ComparisonResult result = planners::runComparison(
                    scenario, settings, context.planners, &context.optimizers,
                    [&](const std::string &planner, unsigned int run, std::size_t done, std::size_t)
                    {
                        progress.update(before + done, scenario.name + " " + planner + " run " +
                                                           std::to_string(run + 1) + "/" + std::to_string(o.runs));
                    });
                before += settings.planners.size() * o.runs;
                writeFileAtomically(o.out + "/" + scenario.name + ".log", result.log);
                runs.insert(runs.end(), result.runs.begin(), result.runs.end());
                // Rewritten after every scenario, so an interrupted comparison keeps what it finished.
                writeFileAtomically(o.out + "/runs.csv", planners::comparisonCsv(runs));
            }
            progress.update(before);
            progress.finish();
            planners::ReportInfo info;
            info.command = commandLine(o);
            info.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            info.timeLimit = o.time;
            info.runs = o.runs;
            info.machine = machine;
            const std::string report = planners::comparisonMarkdown(runs, info);
            writeFileAtomically(o.out + "/report.md", report);
            std::cout << report;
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
        cmd->add_option("--time", o->time, "time limit per run (s)")->capture_default_str()->check(CLI::PositiveNumber);
        cmd->add_option("--runs", o->runs, "runs per planner and scenario")
            ->capture_default_str()
            ->check(positiveInteger());
        cmd->add_option("--out", o->out, "output folder: <scenario>.log (OMPL benchmark log), runs.csv, report.md");
        cmd->add_option("--seed", o->seed, "seed of OMPL's generator and of Junction's planners")
            ->capture_default_str();
        cmd->add_flag("--simplify", o->simplify, "simplify every returned path with OMPL's PathSimplifier first");
        cmd->add_option("--max-step", o->maxStep, "resolution of the conservative motion checks")
            ->capture_default_str()
            ->check(CLI::PositiveNumber);
        cmd->add_option("--goal-tolerance", o->goalTolerance,
                        "per-robot goal tolerance (paths are completed to the goals)")
            ->capture_default_str()
            ->check(CLI::NonNegativeNumber);
        cmd->add_option("--memory", o->memory, "memory limit per run (MB)")
            ->capture_default_str()
            ->check(CLI::PositiveNumber);
        cmd->add_flag("--list-planners", o->listPlanners, "list the planner names and exit");
        return [cmd, o, &context]
        {
            if (*cmd)
                run(*o, context);
        };
    }
} // namespace junction::cli
