#pragma once
// Helpers shared by the study tests: scratch folders and record comparison.

#include "junction/framework/Optimizer.h"
#include "junction/framework/Problem.h"
#include "junction/framework/Registry.h"
#include "junction/framework/study/Results.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unistd.h>
#include <vector>

namespace junction::test
{
    inline bool contains(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }

    /** A fresh folder under the system temp directory, removed at scope exit. */
    class ScratchDir
    {
    public:
        explicit ScratchDir(const std::string &tag)
        {
            static std::atomic<int> counter{0};
            path_ = std::filesystem::temp_directory_path() /
                    ("junction-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
            std::filesystem::remove_all(path_);
            std::filesystem::create_directories(path_);
        }
        ~ScratchDir()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path_, ignored);
        }
        std::string file(const std::string &name) const
        {
            return (path_ / name).string();
        }
        const std::filesystem::path &path() const
        {
            return path_;
        }

    private:
        std::filesystem::path path_;
    };

    /** Sphere with a declared thread-safety level that counts overlapping evaluate() calls on one
        instance (which a runner must never cause for None or Basic) and can fail on request. */
    class ProbeProblem : public Problem
    {
    public:
        static inline std::atomic<int> overlaps{0};
        static inline std::atomic<int> instances{0};

        static ParamSet parameters()
        {
            ParamSet p("probe");
            p.declareInteger("dim", 3, 1, 100, "dimension");
            p.declareChoice("safety", "none", {"none", "basic", "constant"}, "declared thread safety");
            p.declareInteger("fail_after", 0, 0, 1000000, "throw on this evaluation of an instance; 0 = never");
            return p;
        }
        explicit ProbeProblem(const ParamSet &p)
          : dim_(std::size_t(p.integer("dim")))
          , safety_(p.choice("safety"))
          , failAfter_(p.integer("fail_after"))
        {
            bounds_.lower.assign(dim_, -5.0);
            bounds_.upper.assign(dim_, 5.0);
            ++instances;
        }
        std::string name() const override
        {
            return "probe";
        }
        const Bounds &bounds() const override
        {
            return bounds_;
        }
        ThreadSafety threadSafety() const override
        {
            return safety_ == "none" ? ThreadSafety::None
                                     : (safety_ == "basic" ? ThreadSafety::Basic : ThreadSafety::Constant);
        }
        Evaluation evaluate(std::span<const double> x) const override
        {
            if (inUse_++ > 0)
                ++overlaps;
            const long calls = ++calls_;
            double sum = 0.0;
            for (double v : x)
                sum += v * v;
            --inUse_;
            if (failAfter_ > 0 && calls >= failAfter_)
                throw std::runtime_error("probe failure as requested");
            return {sum, sum < 1.0, {{"max_abs", maxAbs(x)}}};
        }

    private:
        static double maxAbs(std::span<const double> x)
        {
            double m = 0.0;
            for (double v : x)
                m = std::max(m, std::fabs(v));
            return m;
        }

        std::size_t dim_;
        std::string safety_;
        long failAfter_;
        Bounds bounds_;
        mutable std::atomic<int> inUse_{0};
        mutable std::atomic<long> calls_{0};
    };

    /** Random search with a declared parameter, so canonical specs have something to fill in; it
        stops by itself after `stop_after` evaluations when that is positive. */
    class ProbeOptimizer : public Optimizer
    {
    public:
        static ParamSet parameters()
        {
            ParamSet p("probe-search");
            p.declareReal("shrink", 1.0, 0.01, 1.0, "fraction of the box sampled around its centre");
            p.declareInteger("stop_after", 0, 0, 1000000, "stop after this many evaluations; 0 = budget");
            return p;
        }
        explicit ProbeOptimizer(const ParamSet &p)
          : Optimizer(p)
        {
        }

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override
        {
            const double shrink = params().real("shrink");
            const auto stopAfter = std::size_t(params().integer("stop_after"));
            const Bounds &b = problem.bounds();
            std::vector<double> x(problem.dimension());
            while (!problem.exhausted() && (stopAfter == 0 || problem.evaluations() < stopAfter))
            {
                for (std::size_t j = 0; j < x.size(); ++j)
                {
                    const double mid = 0.5 * (b.lower[j] + b.upper[j]), half = 0.5 * (b.upper[j] - b.lower[j]);
                    x[j] = rng.uniform(mid - shrink * half, mid + shrink * half);
                }
                problem.evaluate(x);
            }
        }
    };

    inline void registerProbes(Registry<Problem> &problems, Registry<Optimizer> &optimizers)
    {
        problems.add<ProbeProblem>("probe", "test sphere with a thread-safety level");
        optimizers.add<ProbeOptimizer>("probe-search", "test random search");
    }

    /** The records as JSON lines without wall and CPU time (the only fields that may differ between runs),
        sorted by cell, so that two result files can be compared whatever order the runs finished in. */
    inline std::vector<std::string> canonicalRecords(const std::string &resultsPath)
    {
        std::vector<std::tuple<std::string, std::string, std::size_t, std::string>> rows;
        for (RunRecord r : readResults(resultsPath).records)
        {
            r.wallTime = 0.0;
            r.cpuTime.reset();
            rows.emplace_back(r.problem, r.optimizer, r.run, toJsonLine(r));
        }
        std::sort(rows.begin(), rows.end());
        std::vector<std::string> out;
        for (const auto &row : rows)
            out.push_back(std::get<3>(row));
        return out;
    }
} // namespace junction::test
