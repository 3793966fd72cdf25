// junction bench-eval: CPU time of one f(x) evaluation of the lattice problem (lattices, dRRT*,
// trajectories and validator included) on each scenario, on one core. With --problem given more
// than once the problems take turns evaluation by evaluation, so that they share the machine's
// drifts, and each row gives its ratio to the first problem's on the scenario.

#include "Commands.h"
#include "EvaluationTiming.h"
#include "Progress.h"
#include "junction/framework/AtomicFile.h"

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace junction::cli
{
    namespace
    {
        struct EvaluationBenchOptions
        {
            std::vector<std::string> scenarios{"paper-1", "paper-2", "paper-3", "paper-4", "paper-5",
                                               "paper-6", "paper-7", "paper-8", "paper-9", "cross-24"};
            std::size_t evaluations = 21;
            std::string points = "fixed";
            double base = 3.0;
            double height = 1.5;
            std::uint64_t seed = 1;
            std::vector<std::string> problems; // extra lattice parameters, e.g. "iterations=500"; none: {""}
            std::string json;
        };

        void run(const EvaluationBenchOptions &o, Context &context)
        {
            if (o.points != "fixed" && o.points != "random")
                throw UsageError("bench-eval: --points must be fixed or random");
            const std::vector<std::string> problems = o.problems.empty() ? std::vector<std::string>{""} : o.problems;
            for (const std::string &p : problems)
                rejectTwice(p, "scenario", "--scenario", true);
            const bool several = problems.size() > 1;
            EvaluationPoints points;
            points.points = o.points;
            points.base = o.base;
            points.height = o.height;
            points.seed = o.seed;
            // Every scenario and problem made before the table starts: a bad one prints nothing.
            std::vector<std::vector<EvaluationRun>> scenarioRuns(o.scenarios.size());
            for (std::size_t s = 0; s < o.scenarios.size(); ++s)
                for (const std::string &p : problems)
                    scenarioRuns[s].emplace_back(context, o.scenarios[s], p, points);
            nlohmann::json rows = nlohmann::json::array();
            std::cout << "CPU milliseconds of one evaluation (thread time); lattice, search and validation are the\n"
                      << "medians of their wall times"
                      << (several ? "; the problems take turns, ratio: median to the first problem's" : "") << "\n";
            std::cout << std::left << std::setw(14) << "scenario";
            if (several)
                std::cout << std::setw(34) << "problem";
            std::cout << std::right << std::setw(7) << "robots" << std::setw(11) << "median ms" << std::setw(9)
                      << "p90 ms" << std::setw(9) << "wall ms" << std::setw(10) << "lattice" << std::setw(9) << "search"
                      << std::setw(9) << "valid." << std::setw(10) << "feasible" << std::setw(7) << "iters"
                      << std::setw(9) << "rejected" << (several ? "    ratio" : "") << "\n";
            for (std::size_t s = 0; s < o.scenarios.size(); ++s)
            {
                const std::string &name = o.scenarios[s];
                std::vector<EvaluationRun> &runs = scenarioRuns[s];
                Progress progress("bench " + name, o.evaluations * runs.size());
                for (std::size_t k = 0, done = 0; k < o.evaluations; ++k)
                    for (EvaluationRun &run : runs)
                    {
                        run.timeNext();
                        progress.update(++done);
                    }
                progress.finish();
                auto ms = [](double s) { return 1e3 * s; };
                const double first = quantileOf(runs.front().times().cpu, 0.5);
                for (std::size_t r = 0; r < runs.size(); ++r)
                {
                    // The row once, printed from its fields.
                    const EvaluationTimes &t = runs[r].times();
                    const double cpu = quantileOf(t.cpu, 0.5);
                    nlohmann::json row = {{"scenario", name},
                                          {"problem", problems[r]},
                                          {"robots", t.robots},
                                          {"evaluations", o.evaluations},
                                          {"median_cpu_ms", ms(cpu)},
                                          {"p90_cpu_ms", ms(quantileOf(t.cpu, 0.9))},
                                          {"median_wall_ms", ms(quantileOf(t.wall, 0.5))},
                                          {"median_lattice_ms", ms(quantileOf(t.lattice, 0.5))},
                                          {"median_search_ms", ms(quantileOf(t.search, 0.5))},
                                          {"median_validation_ms", ms(quantileOf(t.validation, 0.5))},
                                          {"feasible", t.feasible},
                                          {"validator_rejected", t.rejected},
                                          {"median_iterations", quantileOf(t.iterations, 0.5)}};
                    if (several)
                        row["cpu_ratio_to_first"] = cpu / first;
                    auto field = [&](const char *key) { return row[key].get<double>(); };
                    std::cout << std::left << std::setw(14) << name;
                    if (several)
                        std::cout << std::setw(34) << (problems[r].empty() ? "(defaults)" : problems[r]);
                    std::cout << std::right << std::setw(7) << t.robots << std::fixed << std::setprecision(2)
                              << std::setw(11) << field("median_cpu_ms") << std::setw(9) << field("p90_cpu_ms")
                              << std::setw(9) << field("median_wall_ms") << std::setw(10) << field("median_lattice_ms")
                              << std::setw(9) << field("median_search_ms") << std::setw(9)
                              << field("median_validation_ms") << std::setw(6) << t.feasible << "/" << std::left
                              << std::setw(3) << o.evaluations << std::right << std::setprecision(0) << std::setw(7)
                              << field("median_iterations") << std::setw(9) << t.rejected;
                    if (several)
                        std::cout << std::setprecision(2) << std::setw(9) << field("cpu_ratio_to_first");
                    std::cout << "\n" << std::defaultfloat;
                    rows.push_back(std::move(row));
                }
            }
            if (!o.json.empty())
                writeFileAtomically(o.json, nlohmann::json{{"points", o.points},
                                                           {"base", o.base},
                                                           {"height", o.height},
                                                           {"seed", o.seed},
                                                           {"problems", problems},
                                                           {"rows", rows}}
                                                    .dump(2) +
                                                "\n");
        }
    } // namespace

    Command addBenchEvaluationCommand(CLI::App &app, Context &context)
    {
        auto *cmd = app.add_subcommand("bench-eval", "Time one evaluation of the lattice problem on each scenario");
        auto o = std::make_shared<EvaluationBenchOptions>();
        cmd->add_option("--scenario", o->scenarios, "scenarios to time (repeatable)")->capture_default_str();
        cmd->add_option("--evaluations", o->evaluations, "evaluations per scenario")
            ->capture_default_str()
            ->check(positiveInteger());
        cmd->add_option("--points", o->points,
                        "fixed: every robot at (--base, --height); random: uniform in the bounds")
            ->capture_default_str();
        cmd->add_option("--base", o->base, "b_i of the fixed point")->capture_default_str();
        cmd->add_option("--height", o->height, "h_i of the fixed point")->capture_default_str();
        cmd->add_option("--seed", o->seed, "run seed of the problem and of the random points")->capture_default_str();
        cmd->add_option("--problem", o->problems,
                        "further lattice problem parameters, e.g. iterations=500; repeatable: the problems take turns "
                        "and each row gives its CPU ratio to the first");
        cmd->add_option("--json", o->json, "also write the table to this JSON file")->check(outputFile());
        return [cmd, o, &context]
        {
            if (*cmd)
                run(*o, context);
        };
    }
} // namespace junction::cli
