// junction bench optimizers: runs optimizers on the analytic suite as a study of the one runner
// (resumable records in a folder) and writes Markdown tables of medians and IQRs per (problem,
// dimension, optimizer), each cell compared with random search.

#include "Commands.h"
#include "Progress.h"
#include "ScratchFolder.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/Spec.h"
#include "junction/framework/study/ResultsAnalysis.h"
#include "junction/framework/study/Statistics.h"
#include "junction/framework/study/StudyRunner.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace junction::cli
{
    namespace
    {
        const char *const suite[] = {"sphere", "ellipsoid", "rosenbrock", "rastrigin", "ackley", "griewank"};
        const std::string baseline = "random-search";
        constexpr std::size_t evaluationsPerDimension = 1000;

        struct BenchOptions
        {
            std::vector<std::size_t> dims{10, 30};
            std::size_t seeds = 25;
            std::size_t fes = 0; // 0: evaluationsPerDimension * D
            std::vector<std::string> optimizers;
            std::size_t jobs = 1;
            std::string out;
            std::string results; // folder of the run records; empty: a temporary one
        };

        std::vector<std::string> splitSpecs(const std::vector<std::string> &lists)
        {
            std::vector<std::string> specs;
            for (const auto &list : lists)
                try
                {
                    for (auto &spec : splitSpecList(list))
                        specs.push_back(std::move(spec));
                }
                catch (const ParamError &e)
                {
                    throw UsageError(std::string("--optimizers: ") + e.what());
                }
            return specs;
        }

        std::string number(double v)
        {
            char text[32];
            std::snprintf(text, sizeof text, "%.3g", v);
            return text;
        }

        /** The bench as a study of the one runner: each (function, D) is a problem, run k (1-based)
            is problem instance k with optimizer seed k, the budget is per problem. */
        StudyDefinition benchStudy(const BenchOptions &o, const std::vector<std::string> &specs)
        {
            StudyDefinition study;
            study.name = "bench-optimizers";
            study.description = "junction bench optimizers: the analytic suite, shifted and rotated";
            study.source = "junction bench optimizers";
            for (std::size_t dim : o.dims)
                for (const char *function : suite)
                {
                    StudyProblem p;
                    p.spec =
                        parseSpec(std::string(function) + ":dim=" + std::to_string(dim) + ",shift=true,rotate=true");
                    p.key = toString(p.spec);
                    p.where = "--dims " + std::to_string(dim);
                    p.budget = o.fes != 0 ? o.fes : evaluationsPerDimension * dim;
                    study.problems.push_back(std::move(p));
                }
            for (const auto &spec : specs)
            {
                StudyOptimizer opt;
                opt.spec = parseSpec(spec);
                opt.label = spec;
                opt.where = "--optimizers";
                study.optimizers.push_back(std::move(opt));
            }
            study.runs = o.seeds;
            study.budget = study.problems.front().budget;
            study.seeding = StudySeeding::RunIndex;
            study.instanceParameter = "instance";
            return study;
        }

        /** The Markdown tables, computed from the records alone (a resumed bench gives the same). */
        class BenchTables
        {
        public:
            BenchTables(const BenchOptions &o, const ResultsSet &results, const StudySummary &summary)
              : o_(o)
              , results_(results)
              , summary_(summary)
            {
                const auto it = std::find(results.optimizers.begin(), results.optimizers.end(), baseline);
                baseline_ = std::size_t(it - results.optimizers.begin());
            }

            std::string markdown() const
            {
                std::ostringstream md;
                md << "Command: `" << command() << "` (Junction " JUNCTION_VERSION ", wall time "
                   << durationText(summary_.seconds);
                if (summary_.skipped > 0)
                    md << "; " << summary_.skipped << " of the " << summary_.cells << " runs were already recorded";
                md << ").\n\n"
                   << "Problems: " << suiteList() << " from the analytic suite, shifted and rotated "
                   << "(`shift=true,rotate=true`, box [-5, 5]^D); run k (k = 1.." << o_.seeds
                   << ") uses problem instance k and optimizer seed k, so every optimizer sees the same instances. "
                   << "Budget: " << budgetText() << " evaluations per run. A cell gives the median and the IQR "
                   << "(Q3 - Q1, linear interpolation) of the best cost at the end of the budget over the " << o_.seeds
                   << " runs. \"Beats RS\" means the median is below random search's median in the same cell: a "
                   << "comparison of medians, not a significance test. Ranks order the optimizers of a cell by "
                   << "median (ties share their mean rank).\n\n";
                writeSummary(md);
                for (std::size_t c = 0; c < results_.problems.size(); ++c)
                    writeCell(md, c);
                return md.str();
            }

        private:
            std::size_t optimizers() const
            {
                return results_.optimizers.size();
            }

            std::vector<double> sample(std::size_t cell, std::size_t optimizer) const
            {
                std::vector<double> out;
                for (const RunRecord &r : results_.runs[cell][optimizer])
                    out.push_back(r.bestCost);
                return out;
            }

            std::vector<double> medians(std::size_t cell) const
            {
                std::vector<double> m;
                for (std::size_t k = 0; k < optimizers(); ++k)
                    m.push_back(stats::median(sample(cell, k)));
                return m;
            }

            /** Summed CPU time of the optimizer's runs over all cells. */
            double cpuSeconds(std::size_t optimizer) const
            {
                double sum = 0.0;
                for (const auto &cell : results_.runs)
                    for (const RunRecord &r : cell[optimizer])
                        sum += r.cpuTime.value_or(0.0);
                return sum;
            }

            void writeSummary(std::ostringstream &md) const
            {
                const std::size_t cells = results_.problems.size();
                std::vector<double> meanRank(optimizers(), 0.0);
                std::vector<std::size_t> beats(optimizers(), 0);
                for (std::size_t c = 0; c < cells; ++c)
                {
                    const auto m = medians(c);
                    const auto r = stats::midRanks(m);
                    for (std::size_t k = 0; k < optimizers(); ++k)
                    {
                        meanRank[k] += r[k] / double(cells);
                        beats[k] += m[k] < m[baseline_] ? 1 : 0;
                    }
                }
                std::vector<std::size_t> order(optimizers());
                for (std::size_t k = 0; k < order.size(); ++k)
                    order[k] = k;
                std::stable_sort(order.begin(), order.end(),
                                 [&](std::size_t a, std::size_t b) { return meanRank[a] < meanRank[b]; });
                md << "### Summary over the " << cells << " cells\n\n"
                   << "| optimizer | mean rank | cells beating RS | mean CPU time per run (s) |\n"
                   << "|---|---:|---:|---:|\n";
                for (std::size_t k : order)
                    md << "| " << results_.optimizers[k] << " | " << number(meanRank[k]) << " | "
                       << (k == baseline_ ? std::string("(baseline)")
                                          : std::to_string(beats[k]) + "/" + std::to_string(cells))
                       << " | " << number(cpuSeconds(k) / double(cells * o_.seeds)) << " |\n";
                md << "\n";
            }

            void writeCell(std::ostringstream &md, std::size_t c) const
            {
                const auto m = medians(c);
                const auto r = stats::midRanks(m);
                std::vector<std::size_t> order(optimizers());
                for (std::size_t k = 0; k < order.size(); ++k)
                    order[k] = k;
                std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r[a] < r[b]; });
                const Spec problem = parseSpec(results_.problems[c]); // "sphere:dim=10,shift=true,rotate=true"
                md << "### " << problem.name << ", D = " << problem.params.front().second << ", "
                   << results_.runs[c][0].front().budget << " evaluations\n\n"
                   << "| rank | optimizer | median | IQR | beats RS |\n"
                   << "|---:|---|---:|---:|:---:|\n";
                for (std::size_t k : order)
                {
                    const auto s = sample(c, k);
                    const double iqr = stats::quantile(s, 0.75) - stats::quantile(s, 0.25);
                    md << "| " << number(r[k]) << " | " << results_.optimizers[k] << " | " << number(m[k]) << " | "
                       << number(iqr) << " | "
                       << (k == baseline_        ? "baseline"
                           : m[k] < m[baseline_] ? "yes"
                                                 : "no")
                       << " |\n";
                }
                md << "\n";
            }

            std::string suiteList() const
            {
                std::string out;
                for (const char *function : suite)
                    out += (out.empty() ? "" : ", ") + std::string(function);
                return out;
            }

            std::string budgetText() const
            {
                return o_.fes != 0 ? std::to_string(o_.fes) : std::to_string(evaluationsPerDimension) + " x D";
            }

            std::string command() const
            {
                std::string out =
                    "junction bench optimizers --dims " + joinedNumbers(o_.dims) + " --seeds " + std::to_string(o_.seeds);
                if (o_.fes != 0)
                    out += " --fes " + std::to_string(o_.fes);
                if (!o_.optimizers.empty())
                {
                    std::string list;
                    for (const auto &spec : splitSpecs(o_.optimizers))
                        list += (list.empty() ? "" : ",") + spec;
                    out += " --optimizers " + list;
                }
                out += " --jobs " + std::to_string(o_.jobs);
                if (!o_.results.empty())
                    out += " --results " + o_.results;
                if (!o_.out.empty())
                    out += " --out " + o_.out;
                return out;
            }

            const BenchOptions &o_;
            const ResultsSet &results_;
            const StudySummary &summary_;
            std::size_t baseline_ = 0;
        };

        /** Labels of the optimizers to run: the given specs (or every registered optimizer), random
            search first unless listed. */
        std::vector<std::string> optimizerSpecs(const BenchOptions &o, const Context &context)
        {
            std::vector<std::string> specs;
            if (o.optimizers.empty())
                for (const auto *entry : context.optimizers.entries())
                    specs.push_back(entry->name);
            else
                specs = splitSpecs(o.optimizers);
            if (std::find(specs.begin(), specs.end(), baseline) == specs.end())
                specs.insert(specs.begin(), baseline);
            std::set<std::string> seen;
            for (const auto &spec : specs)
                if (!seen.insert(spec).second)
                    throw UsageError("--optimizers: '" + spec + "' is listed twice");
            return specs;
        }

        void runBench(const BenchOptions &o, Context &context)
        {
            const StudyDefinition study = benchStudy(o, optimizerSpecs(o, context));
            std::optional<ScratchFolder> scratch;
            if (o.results.empty())
                scratch.emplace();
            const std::string folder = o.results.empty() ? scratch->path() : o.results;

            StudyRunOptions options;
            options.jobs = o.jobs;
            options.output = folder;
            const StudySummary summary = runStudyWithProgress("bench", study, context, options);
            const ResultsSet results = loadResultsSet(folder);
            const std::string md = BenchTables(o, results, summary).markdown();
            if (o.out.empty())
            {
                std::cout << md;
                return;
            }
            writeFileAtomically(o.out, md);
            std::cout << "wrote " << o.out << " (" << summary.cells << " runs, " << durationText(summary.seconds) << ")"
                      << (o.results.empty() ? "" : "; records in " + o.results) << "\n";
        }
    } // namespace

    Command addBenchCommand(CLI::App &app, Context &context)
    {
        auto *bench = app.add_subcommand("bench", "Benchmarks");
        bench->require_subcommand(1);
        auto *cmd = bench->add_subcommand(
            "optimizers", "Run optimizers on the analytic suite (shifted, rotated); Markdown tables of medians and "
                          "IQRs, each cell compared with random search");
        auto o = std::make_shared<BenchOptions>();
        cmd->add_option("--dims", o->dims, "dimensions, comma-separated")
            ->delimiter(',')
            ->capture_default_str()
            ->check(positiveInteger());
        cmd->add_option("--seeds", o->seeds, "runs per cell (problem instance k with optimizer seed k)")
            ->capture_default_str()
            ->check(positiveInteger());
        cmd->add_option("--fes", o->fes, "evaluations per run (default: 1000 x D)")->check(positiveInteger());
        cmd->add_option("--optimizers", o->optimizers,
                        "optimizer specs, comma-separated, e.g. rades,nlopt.bobyqa:restarts=false,derand "
                        "(default: every registered optimizer; random-search is always added)");
        cmd->add_option("--jobs", o->jobs, "runs in parallel (the results do not depend on it)")
            ->capture_default_str()
            ->check(positiveInteger());
        cmd->add_option("--out", o->out, "write the Markdown tables to this file instead of stdout")
            ->check(outputFile());
        cmd->add_option("--results", o->results,
                        "keep the run records (results.jsonl, study.json) in this folder; run again to resume, and "
                        "`junction report` reads it (default: a temporary folder)")
            ->check(outputFolder());
        const Command scale = addBenchScaleCommand(*bench, context);
        return [cmd, o, &context, scale]
        {
            if (*cmd)
                runBench(*o, context);
            scale();
        };
    }
} // namespace junction::cli
