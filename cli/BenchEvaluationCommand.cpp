// junction bench-eval: wall time of one f(x) evaluation of the lattice problem (lattices, dRRT*,
// trajectories and validator included) on each scenario, on one core.

#include "Commands.h"
#include "EvaluationTiming.h"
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
            std::string problem; // extra lattice parameters, e.g. "iterations=500"
            std::string json;
        };

        void run(const EvaluationBenchOptions &o, Context &context)
        {
            if (o.points != "fixed" && o.points != "random")
                throw UsageError("bench-eval: --points must be fixed or random");
            rejectTwice(o.problem, "scenario", "--scenario", true);
            nlohmann::json rows = nlohmann::json::array();
            std::cout << "CPU milliseconds of one evaluation (thread time); lattice, search and validation are the\n"
                      << "medians of their wall times\n";
            std::cout << std::left << std::setw(14) << "scenario" << std::right << std::setw(7) << "robots"
                      << std::setw(11) << "median ms" << std::setw(9) << "p90 ms" << std::setw(9) << "wall ms"
                      << std::setw(10) << "lattice" << std::setw(9) << "search" << std::setw(9) << "valid."
                      << std::setw(10) << "feasible" << std::setw(7) << "iters" << std::setw(9) << "rejected"
                      << "\n";
            for (const std::string &name : o.scenarios)
            {
                EvaluationPoints points;
                points.points = o.points;
                points.base = o.base;
                points.height = o.height;
                points.seed = o.seed;
                const EvaluationTimes t =
                    timeEvaluations(context, name, o.problem, o.evaluations, points, "bench " + name);
                const auto quantile = [](const std::vector<double> &v, double q) { return quantileOf(v, q); };
                const std::vector<double> &cpu = t.cpu, &total = t.wall, &lattice = t.lattice, &search = t.search,
                                          &validation = t.validation, &iterations = t.iterations;
                const std::size_t feasible = t.feasible, rejected = t.rejected;
                const std::size_t robots = t.robots;
                auto ms = [](double s) { return 1e3 * s; };
                std::cout << std::left << std::setw(14) << name << std::right << std::setw(7) << robots << std::fixed
                          << std::setprecision(2) << std::setw(11) << ms(quantile(cpu, 0.5)) << std::setw(9)
                          << ms(quantile(cpu, 0.9)) << std::setw(9) << ms(quantile(total, 0.5)) << std::setw(10)
                          << ms(quantile(lattice, 0.5)) << std::setw(9) << ms(quantile(search, 0.5)) << std::setw(9)
                          << ms(quantile(validation, 0.5)) << std::setw(6) << feasible << "/" << std::left
                          << std::setw(3) << o.evaluations << std::right << std::setprecision(0) << std::setw(7)
                          << quantile(iterations, 0.5) << std::setw(9) << rejected << "\n"
                          << std::defaultfloat;
                rows.push_back({{"scenario", name},
                                {"robots", robots},
                                {"evaluations", o.evaluations},
                                {"median_cpu_ms", ms(quantile(cpu, 0.5))},
                                {"p90_cpu_ms", ms(quantile(cpu, 0.9))},
                                {"median_wall_ms", ms(quantile(total, 0.5))},
                                {"median_lattice_ms", ms(quantile(lattice, 0.5))},
                                {"median_search_ms", ms(quantile(search, 0.5))},
                                {"median_validation_ms", ms(quantile(validation, 0.5))},
                                {"feasible", feasible},
                                {"validator_rejected", rejected},
                                {"median_iterations", quantile(iterations, 0.5)}});
            }
            if (!o.json.empty())
                writeFileAtomically(o.json, nlohmann::json{{"points", o.points},
                                                           {"base", o.base},
                                                           {"height", o.height},
                                                           {"seed", o.seed},
                                                           {"problem", o.problem},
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
        cmd->add_option("--problem", o->problem, "further lattice problem parameters, e.g. iterations=500");
        cmd->add_option("--json", o->json, "also write the table to this JSON file")->check(outputFile());
        return [cmd, o, &context]
        {
            if (*cmd)
                run(*o, context);
        };
    }
} // namespace junction::cli
