// junction bench optimizers: runs optimizers on the analytic suite and writes Markdown tables of
// medians and IQRs per (problem, dimension, optimizer), each cell compared with random search.

#include "Commands.h"
#include "Progress.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/Spec.h"
#include "junction/framework/study/Statistics.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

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
        };

        struct Cell
        {
            std::string function;
            std::size_t dim;
            std::size_t budget;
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

        /** CPU time of the calling thread: unlike wall time, it leaves out waits for other jobs (NLopt
            serializes its stochastic runs) and the machine's load. */
        double threadCpuSeconds()
        {
            timespec t{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
            return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
        }

        std::string duration(double seconds)
        {
            char text[48];
            if (seconds < 120)
                std::snprintf(text, sizeof text, "%.1f s", seconds);
            else
                std::snprintf(text, sizeof text, "%.0f s (%.1f min)", seconds, seconds / 60);
            return text;
        }

        std::string joined(const std::vector<std::size_t> &values)
        {
            std::string out;
            for (std::size_t v : values)
                out += (out.empty() ? "" : ",") + std::to_string(v);
            return out;
        }

        std::string number(double v)
        {
            char text[32];
            std::snprintf(text, sizeof text, "%.3g", v);
            return text;
        }

        class Bench
        {
        public:
            Bench(const BenchOptions &o, Context &context)
              : o_(o)
              , context_(context)
            {
                specs_ = o.optimizers.empty() ? registeredNames() : splitSpecs(o.optimizers);
                if (std::find(specs_.begin(), specs_.end(), baseline) == specs_.end())
                    specs_.insert(specs_.begin(), baseline);
                for (const auto &spec : specs_)
                    optimizers_.push_back(context.optimizers.create(spec)); // bad specs fail before any run
                for (std::size_t dim : o.dims)
                    for (const char *function : suite)
                        cells_.push_back({function, dim, o.fes != 0 ? o.fes : evaluationsPerDimension * dim});
                best_.assign(cells_.size() * specs_.size() * o.seeds, 0.0);
                seconds_.assign(specs_.size(), 0.0);
            }

            void run()
            {
                const std::size_t total = best_.size();
                Progress progress("bench", total);
                std::atomic<std::size_t> next{0};
                std::size_t done = 0;
                std::mutex mutex;
                std::exception_ptr error;
                auto worker = [&]
                {
                    for (std::size_t task = next++; task < total; task = next++)
                    {
                        const std::size_t seed = task % o_.seeds + 1;
                        const std::size_t optimizer = task / o_.seeds % specs_.size();
                        const std::size_t cell = task / o_.seeds / specs_.size();
                        double seconds = 0.0;
                        try
                        {
                            best_[task] = runOne(cells_[cell], *optimizers_[optimizer], seed, seconds);
                        }
                        catch (const std::exception &e)
                        {
                            const std::lock_guard<std::mutex> guard(mutex);
                            if (!error)
                                error = std::make_exception_ptr(
                                    std::runtime_error(specs_[optimizer] + " on " + cells_[cell].function +
                                                       " (D = " + std::to_string(cells_[cell].dim) + ", run " +
                                                       std::to_string(seed) + "): " + e.what()));
                            next = total; // the other workers stop after their current run
                            return;
                        }
                        const std::lock_guard<std::mutex> guard(mutex);
                        seconds_[optimizer] += seconds;
                        progress.update(++done, specs_[optimizer] + " on " + cells_[cell].function + "-" +
                                                    std::to_string(cells_[cell].dim));
                    }
                };
                const auto start = std::chrono::steady_clock::now();
                std::vector<std::thread> threads;
                for (std::size_t j = 1; j < o_.jobs; ++j)
                    threads.emplace_back(worker);
                worker();
                for (auto &t : threads)
                    t.join();
                progress.finish();
                if (error)
                    std::rethrow_exception(error);
                wallSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            }

            std::string markdown() const
            {
                std::ostringstream md;
                md << "Command: `" << command() << "` (Junction " JUNCTION_VERSION ", wall time "
                   << duration(wallSeconds_) << ").\n\n"
                   << "Problems: " << suiteList() << " from the analytic suite, shifted and rotated "
                   << "(`shift=true,rotate=true`, box [-5, 5]^D); run k (k = 1.." << o_.seeds
                   << ") uses problem instance k and optimizer seed k, so every optimizer sees the same instances. "
                   << "Budget: " << budgetText() << " evaluations per run. A cell gives the median and the IQR "
                   << "(Q3 - Q1, linear interpolation) of the best cost at the end of the budget over the " << o_.seeds
                   << " runs. \"Beats RS\" means the median is below random search's median in the same cell: a "
                   << "comparison of medians, not a significance test. Ranks order the optimizers of a cell by "
                   << "median (ties share their mean rank).\n\n";
                writeSummary(md);
                for (std::size_t c = 0; c < cells_.size(); ++c)
                    writeCell(md, c);
                return md.str();
            }

            double wallSeconds() const
            {
                return wallSeconds_;
            }
            std::size_t runs() const
            {
                return best_.size();
            }

        private:
            std::vector<std::string> registeredNames() const
            {
                std::vector<std::string> names;
                for (const auto *entry : context_.optimizers.entries())
                    names.push_back(entry->name);
                return names;
            }

            double runOne(const Cell &cell, const Optimizer &optimizer, std::size_t seed, double &seconds) const
            {
                const auto problem =
                    context_.problems.create(cell.function + ":dim=" + std::to_string(cell.dim) +
                                             ",shift=true,rotate=true,instance=" + std::to_string(seed));
                problem->setRunSeed(seed);
                ObservedProblem observed(*problem, cell.budget);
                Rng rng(seed);
                const double start = threadCpuSeconds();
                const double cost = optimizer.minimize(observed, rng).cost;
                seconds = threadCpuSeconds() - start;
                return cost;
            }

            std::vector<double> sample(std::size_t cell, std::size_t optimizer) const
            {
                const auto begin =
                    best_.begin() + static_cast<std::ptrdiff_t>((cell * specs_.size() + optimizer) * o_.seeds);
                return {begin, begin + static_cast<std::ptrdiff_t>(o_.seeds)};
            }

            std::vector<double> medians(std::size_t cell) const
            {
                std::vector<double> m;
                for (std::size_t k = 0; k < specs_.size(); ++k)
                    m.push_back(stats::median(sample(cell, k)));
                return m;
            }

            std::size_t baselineIndex() const
            {
                return static_cast<std::size_t>(std::find(specs_.begin(), specs_.end(), baseline) - specs_.begin());
            }

            void writeSummary(std::ostringstream &md) const
            {
                std::vector<double> meanRank(specs_.size(), 0.0);
                std::vector<std::size_t> beats(specs_.size(), 0);
                for (std::size_t c = 0; c < cells_.size(); ++c)
                {
                    const auto m = medians(c);
                    const auto r = stats::midRanks(m);
                    for (std::size_t k = 0; k < specs_.size(); ++k)
                    {
                        meanRank[k] += r[k] / double(cells_.size());
                        beats[k] += m[k] < m[baselineIndex()] ? 1 : 0;
                    }
                }
                std::vector<std::size_t> order(specs_.size());
                for (std::size_t k = 0; k < order.size(); ++k)
                    order[k] = k;
                std::stable_sort(order.begin(), order.end(),
                                 [&](std::size_t a, std::size_t b) { return meanRank[a] < meanRank[b]; });
                md << "### Summary over the " << cells_.size() << " cells\n\n"
                   << "| optimizer | mean rank | cells beating RS | mean CPU time per run (s) |\n"
                   << "|---|---:|---:|---:|\n";
                for (std::size_t k : order)
                    md << "| " << specs_[k] << " | " << number(meanRank[k]) << " | "
                       << (k == baselineIndex() ? std::string("(baseline)")
                                                : std::to_string(beats[k]) + "/" + std::to_string(cells_.size()))
                       << " | " << number(seconds_[k] / double(cells_.size() * o_.seeds)) << " |\n";
                md << "\n";
            }

            void writeCell(std::ostringstream &md, std::size_t c) const
            {
                const auto m = medians(c);
                const auto r = stats::midRanks(m);
                std::vector<std::size_t> order(specs_.size());
                for (std::size_t k = 0; k < order.size(); ++k)
                    order[k] = k;
                std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r[a] < r[b]; });
                md << "### " << cells_[c].function << ", D = " << cells_[c].dim << ", " << cells_[c].budget
                   << " evaluations\n\n"
                   << "| rank | optimizer | median | IQR | beats RS |\n"
                   << "|---:|---|---:|---:|:---:|\n";
                for (std::size_t k : order)
                {
                    const auto s = sample(c, k);
                    const double iqr = stats::quantile(s, 0.75) - stats::quantile(s, 0.25);
                    md << "| " << number(r[k]) << " | " << specs_[k] << " | " << number(m[k]) << " | " << number(iqr)
                       << " | "
                       << (k == baselineIndex()        ? "baseline"
                           : m[k] < m[baselineIndex()] ? "yes"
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
                    "junction bench optimizers --dims " + joined(o_.dims) + " --seeds " + std::to_string(o_.seeds);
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
                if (!o_.out.empty())
                    out += " --out " + o_.out;
                return out;
            }

            const BenchOptions &o_;
            Context &context_;
            std::vector<std::string> specs_;
            std::vector<OptimizerPtr> optimizers_;
            std::vector<Cell> cells_;
            std::vector<double> best_;    // [cell][optimizer][seed]
            std::vector<double> seconds_; // summed CPU time of the runs per optimizer
            double wallSeconds_ = 0.0;
        };

        void runBench(const BenchOptions &o, Context &context)
        {
            Bench bench(o, context);
            bench.run();
            const std::string md = bench.markdown();
            if (o.out.empty())
            {
                std::cout << md;
                return;
            }
            writeFileAtomically(o.out, md);
            std::cout << "wrote " << o.out << " (" << bench.runs() << " runs, " << duration(bench.wallSeconds())
                      << ")\n";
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
        cmd->add_option("--out", o->out, "write the Markdown tables to this file instead of stdout");
        return [cmd, o, &context]
        {
            if (*cmd)
                runBench(*o, context);
        };
    }
} // namespace junction::cli
