// junction bench scale: the planners on many robots, as `junction compare` runs them (one compare
// folder per scenario, resumable), with one evaluation of each optimizer planner's lattice problem
// timed as `junction bench-eval` times it, and a Markdown table per scenario against the scale
// targets (docs/performance.md). --grow makes grids of more and more robots until every planner has
// broken a limit, and says where and why.

#include "Commands.h"
#include "EvaluationTiming.h"
#include "Progress.h"
#include "ScratchFolder.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/Format.h"
#include "junction/framework/Spec.h"
#include "junction/framework/study/Statistics.h"
#include "junction/planners/Comparison.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/planners/scenario/GridScenario.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <ompl/util/Console.h>
#include <optional>
#include <sstream>

namespace junction::cli
{
    namespace
    {
        struct ScaleOptions
        {
            std::vector<std::string> scenarios{"grid-2x2-16", "grid-2x2-48", "grid-3x3-100", "cross-24"};
            // dRRT* alone gets the iterations of 300 evaluations of 500 iterations each. The time
            // objectives are seeded by seed=auto already (objective=delay,seed=pp is objective=delay).
            std::string planners =
                "PP,dRRT*:iterations=150000,RADES+dRRT*,RADES+dRRT*:seed=pp,RADES+dRRT*:objective=delay,"
                "RADES+dRRT*:objective=makespan";
            unsigned int runs = 5;
            std::size_t fes = 300;
            double time = 600.0;
            std::size_t evaluations = 5;
            std::uint64_t seed = 1;
            double memoryLimit = 2048.0; // MB
            bool grow = false;
            std::vector<std::size_t> growRobots{16, 32, 48, 64, 100, 150, 192, 256, 320, 400};
            std::string out;
            std::string results;
            bool scenariosGiven = false;
        };

        /** A planner of the bench: its spec as run (the budget added to an optimizer planner's), and
            for an optimizer planner the lattice problem parameters its evaluations use. */
        struct ScalePlanner
        {
            std::string spec;
            bool optimizer = false;
            std::string problem; // "seed=pp,objective=delay"; empty for the problem's defaults
            std::string objective = "length";
        };

        /** What the bench knows of one scenario: its runs and the timed evaluations. */
        struct ScenarioResult
        {
            std::string name;
            std::size_t robots = 0;
            std::string grid; // "3 x 3" in --grow
            std::vector<ScalePlanner> planners;
            std::vector<planners::RunRecord> runs;
            std::map<std::string, EvaluationTimes> timing; // by problem parameters
            std::size_t skipped = 0;
        };

        std::string percent(double v, double reference)
        {
            char text[48];
            std::snprintf(text, sizeof text, "%+.1f %%", 100.0 * (v - reference) / reference);
            return text;
        }

        /** The given specs with --fes added to each optimizer planner's (a spec must not set fes itself). */
        std::vector<ScalePlanner> scalePlanners(const ScaleOptions &o, const Context &context)
        {
            std::vector<std::string> specs;
            try
            {
                specs = splitSpecList(o.planners);
            }
            catch (const ParamError &e)
            {
                throw UsageError(std::string("--planners: ") + e.what());
            }
            if (specs.empty())
                throw UsageError("--planners: no planner given");
            const ParamSet problemParams = problems::LatticeRoadmapProblem::parameters();
            std::vector<ScalePlanner> out;
            for (const std::string &text : specs)
            {
                Spec spec;
                try
                {
                    spec = parseSpec(text);
                    context.planners.parameters(spec.name);
                }
                catch (const std::exception &e)
                {
                    throw UsageError(std::string("--planners: ") + e.what());
                }
                ScalePlanner p;
                p.optimizer = context.planners.parameters(spec.name).contains("fes");
                for (const auto &[key, value] : spec.params)
                {
                    if (key == "fes")
                        throw UsageError("--planners: '" + text + "' sets fes; give the budget with --fes");
                    if (p.optimizer && key != "optimizer" && key != "scenario" && problemParams.contains(key))
                        p.problem += (p.problem.empty() ? "" : ",") + key + "=" + value;
                    if (key == "objective")
                        p.objective = value;
                }
                p.spec = text;
                if (p.optimizer)
                    p.spec += (spec.params.empty() ? ":" : ",") + std::string("fes=") + std::to_string(o.fes);
                out.push_back(std::move(p));
            }
            return out;
        }

        std::string commandLine(const ScaleOptions &o)
        {
            std::ostringstream out;
            out << "junction bench scale";
            if (o.grow)
                out << " --grow --grow-robots " << joinedNumbers(o.growRobots);
            else
            {
                out << " --scenario ";
                for (std::size_t k = 0; k < o.scenarios.size(); ++k)
                    out << (k ? "," : "") << o.scenarios[k];
            }
            out << " --planners '" << o.planners << "' --runs " << o.runs << " --fes " << o.fes << " --time " << o.time
                << " --evaluations " << o.evaluations << " --seed " << o.seed;
            if (o.memoryLimit != 2048.0)
                out << " --memory-limit " << o.memoryLimit;
            if (!o.results.empty())
                out << " --results " << o.results;
            if (!o.out.empty())
                out << " --out " << o.out;
            return out.str();
        }

        /** The figures of one planner on one scenario, from its records. */
        struct PlannerFigures
        {
            std::size_t runs = 0;
            std::size_t validated = 0;
            double sumLength = NAN; // medians over the validated runs
            double makespan = NAN;
            double time = NAN; // median over all runs
            double peakMemory = NAN;
            double evaluationsMin = NAN;
            double evaluationsMedian = NAN;
        };

        PlannerFigures figuresOf(const ScenarioResult &s, const ScalePlanner &p)
        {
            PlannerFigures f;
            std::vector<double> lengths, makespans, times, evaluations;
            for (const planners::RunRecord &r : s.runs)
            {
                if (r.spec != p.spec)
                    continue;
                ++f.runs;
                times.push_back(r.time);
                if (std::isfinite(r.peakMemory))
                    f.peakMemory = std::isnan(f.peakMemory) ? r.peakMemory : std::max(f.peakMemory, r.peakMemory);
                if (const auto it = r.ompl.properties.find("evaluations INTEGER"); it != r.ompl.properties.end())
                    evaluations.push_back(std::strtod(it->second.c_str(), nullptr));
                if (r.validated)
                {
                    ++f.validated;
                    lengths.push_back(r.sumLength);
                    makespans.push_back(r.makespan);
                }
            }
            if (!lengths.empty())
            {
                f.sumLength = stats::median(lengths);
                f.makespan = stats::median(makespans);
            }
            if (!times.empty())
                f.time = stats::median(times);
            if (!evaluations.empty())
            {
                f.evaluationsMin = *std::min_element(evaluations.begin(), evaluations.end());
                f.evaluationsMedian = stats::median(evaluations);
            }
            return f;
        }

        /** The target of one evaluation's median CPU time (issue 14): 50 ms at 48 robots, 250 at 100. */
        double evaluationTargetMs(std::size_t robots)
        {
            return robots == 48 ? 50.0 : robots == 100 ? 250.0 : NAN;
        }

        double medianMs(const EvaluationTimes &t)
        {
            return 1e3 * quantileOf(t.cpu, 0.5);
        }

        /** Why the planner breaks a limit on this scenario; empty when it holds them all. */
        std::vector<std::string> brokenLimits(const ScenarioResult &s, const ScalePlanner &p, const ScaleOptions &o)
        {
            const PlannerFigures f = figuresOf(s, p);
            std::vector<std::string> why;
            if (f.validated < f.runs)
                why.push_back("solved " + std::to_string(f.validated) + "/" + std::to_string(f.runs));
            if (f.peakMemory >= o.memoryLimit)
                why.push_back("peak memory " + formatFixed(f.peakMemory, 0) +
                              " MB >= " + formatFixed(o.memoryLimit, 0) + " MB");
            if (p.optimizer && f.evaluationsMin < double(o.fes))
                why.push_back("a run reached only " + formatFixed(f.evaluationsMin, 0) + " of " +
                              std::to_string(o.fes) + " evaluations in --time " + formatFixed(o.time, 0) + " s");
            return why;
        }

        std::string verdict(bool met)
        {
            return met ? "met" : "**missed**";
        }

        void writeScenario(std::ostringstream &md, const ScenarioResult &s, const ScaleOptions &o)
        {
            md << "### " << s.name << " (" << s.robots << " robots" << (s.grid.empty() ? "" : ", grid " + s.grid)
               << ")\n\n";
            const ScalePlanner *pp = nullptr;
            for (const ScalePlanner &p : s.planners)
                if (pp == nullptr && parseSpec(p.spec).name == "PP")
                    pp = &p;
            const PlannerFigures ref = pp ? figuresOf(s, *pp) : PlannerFigures{};
            const double target = evaluationTargetMs(s.robots);
            const auto againstPp = [](double v, double reference)
            {
                if (!std::isfinite(v) || !std::isfinite(reference))
                    return std::string("-");
                return std::string(v <= reference ? "yes, " : "no, ") + percent(v, reference);
            };
            md << "| planner | solved (validated) | sum length | <= PP | makespan | <= PP | evaluations | run time (s) "
                  "| ms / evaluation | peak MB |\n"
               << "|---|---:|---:|---|---:|---|---:|---:|---:|---:|\n";
            for (const ScalePlanner &p : s.planners)
            {
                const PlannerFigures f = figuresOf(s, p);
                std::string evaluations = "-";
                if (std::isfinite(f.evaluationsMedian))
                    evaluations =
                        f.evaluationsMin == f.evaluationsMedian
                            ? formatFixed(f.evaluationsMedian, 0)
                            : formatFixed(f.evaluationsMedian, 0) + " (min " + formatFixed(f.evaluationsMin, 0) + ")";
                std::string ms = "-";
                if (const auto it = s.timing.find(p.problem); p.optimizer && it != s.timing.end())
                {
                    ms = formatFixed(medianMs(it->second), 1);
                    if (std::isfinite(target))
                        ms += " (<= " + formatFixed(target, 0) + ": " +
                              (medianMs(it->second) <= target ? "met" : "missed") + ")";
                }
                md << "| " << p.spec << " | " << f.validated << "/" << f.runs << " | " << formatFixed(f.sumLength, 1)
                   << " | " << (&p == pp ? "(PP)" : againstPp(f.sumLength, ref.sumLength)) << " | "
                   << formatFixed(f.makespan, 1) << " | " << (&p == pp ? "(PP)" : againstPp(f.makespan, ref.makespan))
                   << " | " << evaluations << " | " << formatFixed(f.time, 2) << " | " << ms << " | "
                   << formatFixed(f.peakMemory, 0) << " |\n";
            }
            md << "\n";
            if (!s.timing.empty())
            {
                std::string list;
                for (const auto &[problem, t] : s.timing)
                    list += std::string(list.empty() ? "" : "; ") + (problem.empty() ? "defaults" : problem) + " " +
                            formatFixed(medianMs(t), 1) + " (" + formatFixed(1e3 * quantileOf(t.lattice, 0.5), 1) +
                            " / " + formatFixed(1e3 * quantileOf(t.search, 0.5), 1) + ", " +
                            std::to_string(t.feasible) + "/" + std::to_string(o.evaluations) + " feasible)";
                md << "One evaluation of each lattice problem (every robot at b = 3, h = 1.5; CPU ms, median of "
                   << o.evaluations << "; in brackets lattice / search, wall-time medians): " << list << ".\n\n";
            }
            // The targets of issue 14 for the optimizer planners.
            std::vector<std::string> lines;
            for (const ScalePlanner &p : s.planners)
            {
                if (!p.optimizer)
                    continue;
                const PlannerFigures f = figuresOf(s, p);
                std::string line = "`" + p.spec + "`: solved " + std::to_string(f.validated) + "/" +
                                   std::to_string(f.runs) + " (" + verdict(f.runs > 0 && f.validated == f.runs) + ")";
                if (pp != nullptr && std::isfinite(f.sumLength) && std::isfinite(ref.sumLength))
                    line += "; sum length <= PP's " + verdict(f.sumLength <= ref.sumLength);
                if (pp != nullptr && p.objective != "length" && std::isfinite(f.makespan) &&
                    std::isfinite(ref.makespan))
                    line += "; makespan <= PP's " + verdict(f.makespan <= ref.makespan);
                if (const auto it = s.timing.find(p.problem); it != s.timing.end() && std::isfinite(target))
                    line += "; one evaluation " + formatFixed(medianMs(it->second), 1) + " ms against " +
                            formatFixed(target, 0) + " " + verdict(medianMs(it->second) <= target);
                if (f.evaluationsMin < double(o.fes))
                    line += "; stopped by --time before " + std::to_string(o.fes) + " evaluations";
                lines.push_back(line);
            }
            double peak = NAN;
            for (const planners::RunRecord &r : s.runs)
                if (std::isfinite(r.peakMemory))
                    peak = std::isnan(peak) ? r.peakMemory : std::max(peak, r.peakMemory);
            if (std::isfinite(peak))
                lines.push_back("peak resident memory of any run " + formatFixed(peak, 0) + " MB against " +
                                formatFixed(o.memoryLimit, 0) + " MB " + verdict(peak < o.memoryLimit));
            if (!lines.empty())
            {
                md << "Targets:\n";
                for (const std::string &line : lines)
                    md << "- " << line << "\n";
                md << "\n";
            }
        }

        /** Runs the planners on one scenario (a compare folder of its own under `folder`) and times
            one evaluation of each optimizer planner's problem. */
        ScenarioResult runScenario(const std::string &scenario, const std::vector<ScalePlanner> &scalePlanners,
                                   const ScaleOptions &o, Context &context, const std::string &folder,
                                   const std::string &command)
        {
            ScenarioResult result;
            planners::Scenario loaded = planners::resolveScenario(scenario, planners::referencePlanner());
            result.name = loaded.name;
            result.robots = loaded.robots.size();
            result.planners = scalePlanners;

            planners::ComparisonSettings settings;
            for (const ScalePlanner &p : scalePlanners)
                settings.planners.push_back(p.spec);
            settings.timeLimit = o.time;
            settings.runs = o.runs;
            settings.seed = o.seed;
            const std::string out =
                (std::filesystem::path(folder) / planners::comparisonFolderName(loaded.name)).string();
            std::vector<planners::Scenario> scenarios;
            scenarios.push_back(std::move(loaded));
            planners::ComparisonCells cells(std::move(scenarios), settings, context.planners, &context.optimizers, out);
            planners::ComparisonRunOptions options;
            options.command = command;
            options.machine = loadAverageText();
            Progress progress("scale " + result.name, cells.size());
            options.progress = [&](std::size_t done, std::size_t, const std::string &current)
            { progress.update(done, current); };
            const planners::ComparisonSummary done = planners::runComparison(cells, options);
            progress.finish();
            result.runs = done.runs;
            result.skipped = done.skipped;

            if (o.evaluations > 0)
                for (const ScalePlanner &p : scalePlanners)
                    if (p.optimizer && result.timing.count(p.problem) == 0)
                        result.timing.emplace(
                            p.problem,
                            timeEvaluations(context, scenario, p.problem, o.evaluations, {},
                                            "time " + result.name + (p.problem.empty() ? "" : " " + p.problem)));
            return result;
        }

        /** The grid of --grow for n robots: the smallest square from ceil(n / 48) on that holds them. */
        std::optional<std::pair<int, std::string>> growGrid(std::size_t robots, std::string &why)
        {
            for (int side = std::max(2, int((robots + 47) / 48)); side <= 8; ++side)
            {
                planners::GridOptions grid;
                grid.rows = grid.cols = side;
                grid.robots = int(robots);
                try
                {
                    return std::make_pair(side, planners::gridScenarioText(grid));
                }
                catch (const planners::GridOptionsError &e)
                {
                    why = e.what();
                }
            }
            return std::nullopt;
        }

        void runScale(ScaleOptions o, Context &context)
        {
            if (o.grow && o.scenariosGiven)
                throw UsageError("bench scale: --grow makes its own grids; give --grow-robots, not --scenario");
            if (o.growRobots.empty() || !std::is_sorted(o.growRobots.begin(), o.growRobots.end()))
                throw UsageError("bench scale: --grow-robots must be increasing numbers of robots");
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            const std::vector<ScalePlanner> planners = scalePlanners(o, context);
            std::optional<ScratchFolder> scratch;
            if (o.results.empty())
                scratch.emplace();
            const std::string folder = o.results.empty() ? scratch->path() : o.results;
            std::filesystem::create_directories(folder);
            const std::string command = commandLine(o);
            const auto started = std::chrono::steady_clock::now();
            const std::string machine = loadAverageText();

            std::ostringstream body;
            std::size_t skipped = 0, runs = 0;
            if (!o.grow)
                for (const std::string &scenario : o.scenarios)
                {
                    const ScenarioResult s = runScenario(scenario, planners, o, context, folder, command);
                    skipped += s.skipped;
                    runs += s.runs.size();
                    writeScenario(body, s, o);
                }
            else
            {
                std::vector<ScalePlanner> active = planners;
                std::vector<std::string> breaks; // "| planner | holds up to | breaks at | why |" rows
                std::map<std::string, std::size_t> heldUpTo;
                std::string stop;
                for (std::size_t n : o.growRobots)
                {
                    std::string why;
                    const auto grid = growGrid(n, why);
                    if (!grid)
                    {
                        stop = "the generator cannot place " + std::to_string(n) +
                               " robots on a grid of up to 8 x 8 (" + why + ")";
                        break;
                    }
                    const std::string name = "grid-" + std::to_string(grid->first) + "x" + std::to_string(grid->first) +
                                             "-" + std::to_string(n);
                    const std::string file = (std::filesystem::path(folder) / (name + ".yaml")).string();
                    writeFileAtomically(file, grid->second);
                    ScenarioResult s = runScenario(file, active, o, context, folder, command);
                    s.grid = std::to_string(grid->first) + " x " + std::to_string(grid->first);
                    skipped += s.skipped;
                    runs += s.runs.size();
                    writeScenario(body, s, o);
                    std::vector<ScalePlanner> still;
                    for (const ScalePlanner &p : active)
                    {
                        const auto limits = brokenLimits(s, p, o);
                        if (limits.empty())
                        {
                            heldUpTo[p.spec] = n;
                            still.push_back(p);
                            continue;
                        }
                        std::string reasons;
                        for (const std::string &l : limits)
                            reasons += (reasons.empty() ? "" : "; ") + l;
                        breaks.push_back("| " + p.spec + " | " +
                                         (heldUpTo.count(p.spec) ? std::to_string(heldUpTo[p.spec]) : "-") + " | " +
                                         std::to_string(n) + " | " + reasons + " |");
                    }
                    active = std::move(still);
                    if (active.empty())
                        break;
                }
                if (stop.empty() && !active.empty())
                    stop = "every --grow-robots size was run";
                std::ostringstream summary;
                summary << "### Where it breaks\n\n"
                        << "A planner breaks a limit at N when a run of it is not validated, its peak memory reaches "
                        << formatFixed(o.memoryLimit, 0)
                        << " MB, or (an optimizer planner) a run stops at --time before " << o.fes
                        << " evaluations; it is not run on larger N.\n\n"
                        << "| planner | every limit held up to N | breaks at N | why |\n|---|---:|---:|---|\n";
                for (const std::string &row : breaks)
                    summary << row << "\n";
                for (const ScalePlanner &p : active)
                    summary << "| " << p.spec << " | "
                            << (heldUpTo.count(p.spec) ? std::to_string(heldUpTo[p.spec]) : "-")
                            << " | - | held every limit |\n";
                if (!stop.empty())
                    summary << "\nGrowth ended: " << stop << ".\n";
                body.str(summary.str() + "\n" + body.str());
            }

            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            std::ostringstream md;
            md << "Command: `" << command << "` (Junction " JUNCTION_VERSION ", wall time " << durationText(seconds);
            if (skipped > 0)
                md << "; " << skipped << " of the " << runs << " runs were already recorded";
            if (!machine.empty())
                md << "; " << machine;
            md << ").\n\n"
               << "Each planner runs as `junction compare` runs it (validated plans only count), " << o.runs
               << " runs per scenario, at most " << formatFixed(o.time, 0) << " s per run; the optimizer planners get "
               << o.fes << " evaluations. Medians over the validated runs; \"<= PP\" compares with PP's median. "
               << "Solved, lengths and makespans do not depend on the machine's speed unless a run stopped at "
               << "--time (evaluations below " << o.fes << ", or a planner bounded by time alone). Peak MB: the "
               << "largest resident memory of the process while a run went on. ms / evaluation: CPU time of one "
               << "evaluation of the optimizer planner's lattice problem, as `junction bench-eval` measures it, "
               << "against the targets (48 robots <= 50 ms, 100 robots <= 250 ms).\n\n"
               << body.str();
            if (o.out.empty())
            {
                std::cout << md.str();
                return;
            }
            writeFileAtomically(o.out, md.str());
            std::cout << "wrote " << o.out << " (" << runs << " runs, " << durationText(seconds) << ")"
                      << (o.results.empty() ? "" : "; records in " + o.results) << "\n";
        }
    } // namespace

    Command addBenchScaleCommand(CLI::App &bench, Context &context)
    {
        auto *cmd = bench.add_subcommand(
            "scale", "Planners on many robots (compare's runs, bench-eval's timing): a Markdown table per scenario "
                     "against the scale targets; --grow adds robots until each planner breaks a limit");
        auto o = std::make_shared<ScaleOptions>();
        cmd->add_option("--scenario", o->scenarios, "built-in scenario names or scenario files (comma list)")
            ->delimiter(',')
            ->capture_default_str();
        cmd->add_option("--planners", o->planners,
                        "planner specs, comma separated as in compare; an optimizer planner's budget is --fes")
            ->capture_default_str();
        cmd->add_option("--runs", o->runs, "runs per planner and scenario (seeds)")
            ->capture_default_str()
            ->check(positiveInteger());
        cmd->add_option("--fes", o->fes, "evaluations of each optimizer planner's run")
            ->capture_default_str()
            ->check(positiveInteger());
        cmd->add_option("--time", o->time, "time limit per run (s)")->capture_default_str()->check(positiveNumber());
        cmd->add_option("--evaluations", o->evaluations,
                        "evaluations timed per scenario and optimizer planner problem (0: none)")
            ->capture_default_str();
        cmd->add_option("--seed", o->seed, "seed of the runs, as compare's --seed")->capture_default_str();
        cmd->add_option("--memory-limit", o->memoryLimit, "peak resident memory a run must stay below (MB)")
            ->capture_default_str()
            ->check(positiveNumber());
        cmd->add_flag("--grow", o->grow,
                      "make grids of --grow-robots robots in turn, until every planner has broken a limit");
        cmd->add_option("--grow-robots", o->growRobots, "robot counts of --grow, increasing (comma list)")
            ->delimiter(',')
            ->capture_default_str()
            ->check(positiveInteger());
        cmd->add_option("--out", o->out, "write the Markdown tables to this file instead of stdout")
            ->check(outputFile());
        cmd->add_option("--results", o->results,
                        "keep the runs in this folder (one compare folder per scenario, and --grow's grids); run "
                        "again to resume (default: a temporary folder)")
            ->check(outputFolder());
        return [cmd, o, &context]
        {
            if (!*cmd)
                return;
            ScaleOptions options = *o;
            options.scenariosGiven = cmd->count("--scenario") > 0;
            runScale(options, context);
        };
    }
} // namespace junction::cli
