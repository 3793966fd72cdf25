// junction bench-eval: wall time of one f(x) evaluation of the lattice problem (lattices, dRRT*,
// trajectories and validator included) on each scenario, on one core.

#include "Commands.h"
#include "Progress.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/Rng.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <algorithm>
#include <chrono>
#include <ctime>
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

        /** CPU time of the calling thread: what "one core" measures on a shared machine. */
        double threadSeconds()
        {
            timespec t{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
            return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
        }

        double quantile(std::vector<double> v, double q)
        {
            std::sort(v.begin(), v.end());
            const double pos = q * double(v.size() - 1);
            const auto lo = static_cast<std::size_t>(pos);
            const std::size_t hi = std::min(lo + 1, v.size() - 1);
            return v[lo] + (pos - double(lo)) * (v[hi] - v[lo]);
        }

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
                const std::string spec =
                    "lattice:scenario=\"" + name + "\"" + (o.problem.empty() ? "" : "," + o.problem);
                const auto created = context.problems.create(spec);
                auto *problem = dynamic_cast<problems::LatticeRoadmapProblem *>(created.get());
                if (problem == nullptr)
                    throw UsageError("bench-eval: " + spec + " is not a lattice problem");
                problem->setRunSeed(o.seed);
                const Bounds &bounds = problem->bounds();
                Rng rng(deriveSeed(o.seed, {hashName(name)}));
                std::vector<double> cpu, total, lattice, search, validation, iterations;
                std::size_t feasible = 0, rejected = 0;
                Progress progress("bench " + name, o.evaluations);
                for (std::size_t k = 0; k < o.evaluations; ++k)
                {
                    std::vector<double> x(bounds.dimension());
                    for (std::size_t d = 0; d < x.size(); ++d)
                        x[d] = o.points == "random" ? rng.uniform(bounds.lower[d], bounds.upper[d])
                                                    : (d % 2 == 0 ? o.base : o.height);
                    const auto start = std::chrono::steady_clock::now();
                    const double cpuStart = threadSeconds();
                    const problems::LatticePlan plan = problem->plan(x);
                    const Evaluation e = problem->grade(plan);
                    cpu.push_back(threadSeconds() - cpuStart);
                    total.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
                    lattice.push_back(plan.latticeSeconds);
                    search.push_back(plan.searchSeconds);
                    validation.push_back(plan.validationSeconds);
                    iterations.push_back(plan.iterations);
                    feasible += e.feasible ? 1 : 0;
                    rejected += e.metrics.at("validator_rejected") > 0.0 ? 1 : 0;
                    progress.update(k + 1);
                }
                progress.finish();
                const std::size_t robots = bounds.dimension() / 2;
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
