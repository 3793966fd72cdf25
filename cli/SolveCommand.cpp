// junction solve: optimizes the lattice parameters x of a scenario, then writes the validated
// solution (solution.json), a summary and pictures to a directory.

#include "Commands.h"
#include "Progress.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/PngExport.h"
#include "junction/framework/Spec.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/planners/lattice/LatticePicture.h"
#include "junction/planners/scenario/ScenarioJson.h"
#include "junction/planners/scenario/Solution.h"
#include "junction/planners/scenario/SolutionPictures.h"
#include "junction/planners/scenario/Viewer.h"
#include "junction/problems/lattice/Solve.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ompl/config.h>
#include <sstream>

namespace junction::cli
{
    namespace
    {
        struct SolveOptions
        {
            std::string scenario;
            std::string optimizer = "rades";
            std::size_t fes = 300;
            std::uint64_t seed = 1;
            std::string out;
            std::string problem; // further lattice parameters, e.g. "iterations=4000"
            std::size_t snapshots = 8;
            double timeLimit = 0.0; // seconds of the search; 0 is none
        };

        nlohmann::json versions()
        {
            // Debian's ompl/config.h leaves OMPL_VERSION empty; the numeric parts are set.
            return {{"junction", JUNCTION_VERSION},
                    {"ompl", std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                                 std::to_string(OMPL_PATCH_VERSION)}};
        }

        void run(const SolveOptions &o, Context &context)
        {
            rejectTwice(o.problem, "scenario", "--scenario", true);
            const planners::Scenario scenario = planners::resolveScenario(o.scenario, planners::referencePlanner());
            ParamSet params = context.problems.parameters("lattice");
            if (!o.problem.empty())
                params.setAll(parseSpec("lattice:" + o.problem).params);
            problems::LatticeRoadmapProblem problem(scenario, params);
            const auto optimizer = context.optimizers.create(o.optimizer);

            Progress progress("solve " + scenario.name, o.fes);
            problems::SolveSettings settings;
            settings.budget = o.fes;
            settings.seed = o.seed;
            settings.timeLimit = o.timeLimit;
            settings.listener = [&](const ObservedProblem &p)
            {
                std::ostringstream detail;
                detail << "best " << std::setprecision(6) << p.bestCost() << (p.best().feasible ? "" : " (infeasible)");
                progress.update(p.evaluations(), detail.str());
            };
            const nlohmann::json optimizerJson = {{"name", optimizer->name()},
                                                  {"params", optimizer->params().toString()}};
            settings.extra = {{"optimizer", optimizerJson}, {"versions", versions()}};
            const problems::SolveResult solved = problems::solve(problem, *optimizer, settings);
            progress.finish();
            const OptimizationResult &result = solved.optimization;
            const double seconds = solved.seconds;

            nlohmann::json summary = {{"scenario", scenario.name},
                                      {"robots", scenario.robots.size()},
                                      {"problem", problem.name()},
                                      {"optimizer", optimizerJson},
                                      {"budget", o.fes},
                                      {"evaluations", result.evaluations},
                                      {"seed", o.seed},
                                      {"feasible", result.feasible},
                                      {"cost", result.cost},
                                      {"x", result.x},
                                      {"trace", solved.trace},
                                      {"wall_time", seconds},
                                      {"metrics", solved.metrics},
                                      {"versions", versions()}};
            std::string stopped; // " (stopped by --time-limit 5 s)"
            if (solved.stoppedByTimeLimit)
            {
                summary["stopped"] = "time_limit";
                summary["time_limit"] = o.timeLimit;
                std::ostringstream note;
                note << " (stopped by --time-limit " << o.timeLimit << " s)";
                stopped = note.str();
            }
            const std::filesystem::path dir(o.out);
            if (!solved.feasible)
            {
                writeFileAtomically((dir / "summary.json").string(), summary.dump(2) + "\n");
                // Unseeded dRRT* rarely brings many robots home in its iterations; the seed does.
                std::string hint;
                if (!solved.metrics.contains("seed_solved") && solved.metrics.contains("robots_at_goal"))
                    hint = "; the best evaluation brought " +
                           std::to_string(static_cast<long>(solved.metrics.at("robots_at_goal"))) + " of " +
                           std::to_string(scenario.robots.size()) +
                           " robots home: --problem seed=pp seeds every evaluation with prioritized planning "
                           "(docs/planning.md, \"Seeding with prioritized planning\")";
                throw std::runtime_error("no feasible solution for " + scenario.name + " within " +
                                         std::to_string(result.evaluations) + " evaluations" + stopped +
                                         " (best penalty " + std::to_string(result.cost) + "); see " +
                                         (dir / "summary.json").string() + hint);
            }
            const problems::LatticePlan &plan = solved.plan;
            const planners::ValidationReport &check = solved.check;

            std::vector<const planners::LatticeRoadmap *> roadmaps;
            for (const auto &r : plan.roadmaps)
                roadmaps.push_back(r.get());
            std::ostringstream length;
            length << std::fixed << std::setprecision(2) << check.totalLength;
            const std::string lattices = planners::latticePicture(
                scenario, roadmaps, scenario.name + ": reference paths and lattices at the best x");
            const std::string trajectories = planners::trajectoryPicture(
                scenario, plan.trajectories, scenario.name + ": trajectories, sum of lengths " + length.str());
            const std::string snapshots = planners::snapshotPicture(scenario, plan.trajectories, o.snapshots);
            const std::string page =
                planners::viewerPage({{scenario.name + ": " + optimizer->name() + ", seed " + std::to_string(o.seed),
                                       solved.solution, planners::latticeEdges(roadmaps)}},
                                     "Junction: " + scenario.name);
            if (problem.planner().settings().objective.timed())
                summary["final_runs_tightened"] = plan.finalRunsTightened;
            summary["files"] = {"solution.json", "plan.html", "lattices.svg", "trajectories.svg", "snapshots.svg"};
            summary["validation"] = {
                {"sum_length", check.totalLength},     {"makespan", check.makespan},
                {"flowtime", check.flowtime},          {"delay", check.delay},
                {"min_clearance", check.minClearance}, {"min_map_clearance", check.minMapClearance}};

            writeFileAtomically((dir / "lattices.svg").string(), lattices);
            writeFileAtomically((dir / "trajectories.svg").string(), trajectories);
            writeFileAtomically((dir / "snapshots.svg").string(), snapshots);
            bool pngs = true;
            for (const char *picture : {"lattices.svg", "trajectories.svg", "snapshots.svg"})
                pngs = writePngBeside((dir / picture).string()) && pngs;
            writeFileAtomically((dir / "summary.json").string(), summary.dump(2) + "\n");
            writeFileAtomically((dir / "plan.html").string(), page);
            writeFileAtomically((dir / "solution.json").string(), solved.solutionText);

            std::cout << std::setprecision(10) << "scenario     " << scenario.name << " (" << scenario.robots.size()
                      << " robots)\n"
                      << "optimizer    " << optimizer->name() << "\n"
                      << "seed         " << o.seed << "\n"
                      << "evaluations  " << result.evaluations << " / " << o.fes << stopped << "\n"
                      << "cost         " << plan.cost << "  (lower bound at this x " << plan.lowerBound << ")\n";
            if (plan.finalRunsTightened > 0)
                std::cout << "             " << plan.finalRunsTightened
                          << " robots' final runs driven at full speed; the best evaluation's cost was " << result.cost
                          << "\n";
            std::cout << "makespan     " << check.makespan << "  (flowtime " << check.flowtime << ", delay "
                      << check.delay << ", sum length " << check.totalLength << ")\n"
                      << "clearance    " << check.minClearance << "\n"
                      << "wall time    " << std::setprecision(3) << seconds << " s\n"
                      << "written      " << (dir / "solution.json").string()
                      << ", plan.html, summary.json, lattices.svg, "
                      << "trajectories.svg, snapshots.svg" << (pngs ? " (and a PNG of each)" : "") << "\n";
        }
    } // namespace

    Command addSolveCommand(CLI::App &app, Context &context)
    {
        auto *cmd = app.add_subcommand("solve", "Plan a scenario: optimize the lattices, write the validated solution");
        auto o = std::make_shared<SolveOptions>();
        cmd->add_option("--scenario", o->scenario, "built-in scenario name or scenario file")->required();
        cmd->add_option("--optimizer", o->optimizer, "optimizer spec, e.g. rades:F=0.7")->capture_default_str();
        cmd->add_option("--fes", o->fes, "evaluation budget (MaxFEs)")->capture_default_str()->check(positiveInteger());
        cmd->add_option("--seed", o->seed, "run seed of the optimizer and of dRRT*")->capture_default_str();
        cmd->add_option("--out", o->out, "output directory (created if missing)")->required()->check(outputFolder());
        cmd->add_option("--problem", o->problem, "further lattice problem parameters, e.g. iterations=4000");
        cmd->add_option("--snapshots", o->snapshots, "panels in snapshots.svg")
            ->capture_default_str()
            ->check(between(2, 64));
        cmd->add_option("--time-limit", o->timeLimit,
                        "stop the search after SECONDS of wall time and write the best plan found so far, marked "
                        "\"stopped\": \"time_limit\" (checked before each evaluation; one started is finished)")
            ->check(positiveNumber());
        return [cmd, o, &context]
        {
            if (*cmd)
                run(*o, context);
        };
    }
} // namespace junction::cli
