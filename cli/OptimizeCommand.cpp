#include "Commands.h"
#include "Progress.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/CrashReport.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace junction::cli
{
    namespace
    {
        struct OptimizeOptions
        {
            std::string problem;
            std::string optimizer = "random-search";
            std::size_t fes = 1000;
            std::uint64_t seed = 1;
            std::string json;
        };

        std::string formatVector(const std::vector<double> &x)
        {
            std::ostringstream out;
            out << std::setprecision(6) << "[";
            for (std::size_t i = 0; i < x.size(); ++i)
                out << (i ? ", " : "") << x[i];
            out << "]";
            return out.str();
        }

        void run(const OptimizeOptions &o, Context &context)
        {
            const auto problem = context.problems.create(o.problem);
            const auto optimizer = context.optimizers.create(o.optimizer);
            problem->setRunSeed(o.seed);
            ObservedProblem observed(*problem, o.fes);
            Progress progress("optimize", o.fes);
            observed.setListener(
                [&](const ObservedProblem &p)
                {
                    std::ostringstream detail;
                    detail << "best " << std::setprecision(6) << p.bestCost();
                    progress.update(p.evaluations(), detail.str());
                });
            Rng rng(o.seed);
            std::string plugins;
            for (const std::string &path : context.plugins)
                plugins += (plugins.empty() ? " (plugins loaded: " : ", ") + path;
            const CrashScope crash("running optimizer '" + optimizer->name() + "' on problem '" + problem->name() +
                                   "'" + (plugins.empty() ? "" : plugins + ")"));
            const OptimizationResult result = optimizer->minimize(observed, rng);
            progress.finish();
            const double seconds = observed.elapsedSeconds();

            std::cout << std::setprecision(10);
            std::cout << "problem      " << problem->name() << "\n"
                      << "optimizer    " << optimizer->name() << (optimizer->params().specs().empty() ? "" : ":")
                      << optimizer->params().toString() << "\n"
                      << "seed         " << o.seed << "\n"
                      << "evaluations  " << result.evaluations << " / " << o.fes << "\n"
                      << "best f       ";
            if (result.evaluations == 0)
                std::cout << "no evaluation\n";
            else
                std::cout << result.cost << (result.feasible ? "" : "  (infeasible)") << "\n";
            std::cout << "best x       " << formatVector(result.x) << "\n"
                      << "wall time    " << std::setprecision(3) << seconds << " s\n";

            if (o.json.empty())
                return;
            nlohmann::json out;
            out["junction_version"] = JUNCTION_VERSION;
            out["problem"] = problem->name();
            out["optimizer"] = {{"name", optimizer->name()}, {"params", optimizer->params().toString()}};
            out["seed"] = o.seed;
            out["budget"] = o.fes;
            out["evaluations"] = result.evaluations;
            out["best_cost"] = result.evaluations > 0 && std::isfinite(result.cost) ? nlohmann::json(result.cost)
                                                                                    : nlohmann::json(nullptr);
            out["feasible"] = result.feasible;
            out["best_x"] = result.x;
            out["metrics"] = observed.hasBest() ? observed.best().metrics : std::map<std::string, double>{};
            out["trace"] = observed.trace();
            out["wall_time"] = seconds;
            writeFileAtomically(o.json, out.dump(2) + "\n");
        }
    } // namespace

    Command addOptimizeCommand(CLI::App &app, Context &context)
    {
        auto *cmd = app.add_subcommand("optimize", "Minimize a registered problem with a registered optimizer");
        auto o = std::make_shared<OptimizeOptions>();
        cmd->add_option("--problem", o->problem, "problem spec, e.g. rosenbrock:dim=10,rotate=true")->required();
        cmd->add_option("--optimizer", o->optimizer, "optimizer spec, e.g. rades:F=0.7,CR=0.5")->capture_default_str();
        cmd->add_option("--fes", o->fes, "evaluation budget (MaxFEs)")->capture_default_str()->check(positiveInteger());
        cmd->add_option("--seed", o->seed, "run seed of the optimizer (and of the problem's own randomness)")
            ->capture_default_str();
        cmd->add_option("--json", o->json, "also write the result, with the best-so-far trace, to this JSON file")
            ->check(outputFile());
        return [cmd, o, &context]
        {
            if (*cmd)
                run(*o, context);
        };
    }
} // namespace junction::cli
