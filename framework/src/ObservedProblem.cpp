#include "junction/framework/ObservedProblem.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace junction
{
    namespace
    {
        /** Shortest text that reads back as the same double, so messages show what was proposed. */
        std::string exact(double v)
        {
            char buffer[32];
            const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
            return std::string(buffer, result.ptr);
        }
    } // namespace

    bool Bounds::contains(std::span<const double> x) const
    {
        if (x.size() != lower.size())
            return false;
        for (std::size_t i = 0; i < x.size(); ++i)
            if (!(x[i] >= lower[i] && x[i] <= upper[i])) // also false for NaN
                return false;
        return true;
    }

    ObservedProblem::ObservedProblem(const Problem &problem, std::size_t budget)
      : problem_(problem)
      , budget_(budget)
      , start_(std::chrono::steady_clock::now())
    {
        trace_.reserve(
            std::min<std::size_t>(budget, 1 << 16)); // a huge budget (or --time-limit) must not reserve it all
    }

    void ObservedProblem::checkPoint(std::span<const double> x) const
    {
        const Bounds &b = bounds();
        if (x.size() != b.dimension())
        {
            std::ostringstream msg;
            msg << problem_.name() << ": point of dimension " << x.size() << " where " << b.dimension()
                << " is expected";
            throw OutOfBounds(msg.str());
        }
        for (std::size_t i = 0; i < x.size(); ++i)
            if (!(x[i] >= b.lower[i] && x[i] <= b.upper[i]))
            {
                throw OutOfBounds(problem_.name() + ": x[" + std::to_string(i) + "] = " + exact(x[i]) +
                                  " is outside the bounds [" + exact(b.lower[i]) + ", " + exact(b.upper[i]) +
                                  "]; optimizers must repair points before evaluating them");
            }
    }

    double ObservedProblem::evaluate(std::span<const double> x)
    {
        if (exhausted())
            throw BudgetExhausted(problem_.name() + ": evaluation budget of " + std::to_string(budget_) + " is spent");
        if (timeLimit_ > 0.0 && elapsedSeconds() >= timeLimit_)
        {
            stoppedByTimeLimit_ = true;
            throw BudgetExhausted(problem_.name() + ": time limit of " + exact(timeLimit_) + " s is reached");
        }
        checkPoint(x);
        Evaluation e = problem_.evaluate(x);
        if (!std::isfinite(e.cost))
        {
            e.cost = std::numeric_limits<double>::infinity();
            e.feasible = false;
        }
        if (trace_.empty() || e.cost < best_.cost)
        {
            best_ = e;
            bestX_.assign(x.begin(), x.end());
        }
        trace_.push_back(best_.cost);
        if (listener_)
            listener_(*this);
        return e.cost;
    }

    double ObservedProblem::elapsedSeconds() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
} // namespace junction
