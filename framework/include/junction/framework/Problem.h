#pragma once
// The black-box problem contract every optimizer sees.

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace junction
{
    /** Box bounds, one interval per dimension. */
    struct Bounds
    {
        std::vector<double> lower;
        std::vector<double> upper;

        std::size_t dimension() const
        {
            return lower.size();
        }
        bool contains(std::span<const double> x) const;
    };

    /** What one evaluation returns: the cost to minimise, whether the point is feasible, and
        named side metrics (e.g. makespan, planner iterations). */
    struct Evaluation
    {
        double cost = 0.0;
        bool feasible = true;
        std::map<std::string, double> metrics;
    };

    /** How a problem may be shared between threads (pagmo's levels).
        None: one thread at a time; Basic: distinct copies may run concurrently;
        Constant: evaluate() may be called concurrently on one object. */
    enum class ThreadSafety
    {
        None,
        Basic,
        Constant
    };

    class Problem
    {
    public:
        virtual ~Problem() = default;

        virtual std::string name() const = 0;
        virtual const Bounds &bounds() const = 0;
        /** Must be deterministic for a given x (and run seed, see setRunSeed). */
        virtual Evaluation evaluate(std::span<const double> x) const = 0;

        virtual ThreadSafety threadSafety() const
        {
            return ThreadSafety::Constant;
        }

        /** Problems with internal randomness (a sampling planner) derive it from this seed and x. */
        virtual void setRunSeed(std::uint64_t /*seed*/)
        {
        }

        std::size_t dimension() const
        {
            return bounds().dimension();
        }
    };

    using ProblemPtr = std::shared_ptr<Problem>;
} // namespace junction
