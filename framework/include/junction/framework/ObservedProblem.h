#pragma once
// The evaluation boundary (the COCO/IOH observer idea): every optimizer evaluates through this
// wrapper, so budgets, bounds checks, NaN handling and logging are identical for all of them.

#include "junction/framework/Problem.h"

#include <chrono>
#include <functional>
#include <span>
#include <stdexcept>
#include <vector>

namespace junction
{
    /** Thrown when an optimizer asks for an evaluation past the budget; the evaluation is not run. */
    class BudgetExhausted : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /** Thrown when an optimizer proposes a point outside the box or of the wrong dimension. */
    class OutOfBounds : public std::invalid_argument
    {
    public:
        using std::invalid_argument::invalid_argument;
    };

    class ObservedProblem
    {
    public:
        using Listener = std::function<void(const ObservedProblem &)>;

        ObservedProblem(const Problem &problem, std::size_t budget);

        /** Evaluates x and returns its cost; NaN and +-inf costs are recorded as +inf (worst).
            Throws BudgetExhausted when no evaluation is left or the time limit is reached,
            OutOfBounds for an invalid x. */
        double evaluate(std::span<const double> x);

        const Problem &problem() const
        {
            return problem_;
        }
        std::size_t dimension() const
        {
            return problem_.dimension();
        }
        const Bounds &bounds() const
        {
            return problem_.bounds();
        }

        std::size_t budget() const
        {
            return budget_;
        }
        std::size_t evaluations() const
        {
            return trace_.size();
        }
        std::size_t remaining() const
        {
            return budget_ - trace_.size();
        }
        bool exhausted() const
        {
            return remaining() == 0;
        }

        bool hasBest() const
        {
            return !trace_.empty();
        }
        const std::vector<double> &bestX() const
        {
            return bestX_;
        }
        double bestCost() const
        {
            return best_.cost;
        }
        /** The full evaluation (feasibility, metrics) of the best point so far. */
        const Evaluation &best() const
        {
            return best_;
        }
        /** Best-so-far cost after each evaluation; trace()[k] is the best of the first k+1. */
        const std::vector<double> &trace() const
        {
            return trace_;
        }
        /** Wall time since construction. */
        double elapsedSeconds() const;

        /** A second budget, in wall time (`--time-limit`): once `seconds` have passed since
            construction, the next evaluation is refused as a spent budget would be, so the
            optimizer ends normally with the best so far. An evaluation that has started is never
            cut. 0 means none. */
        void setTimeLimit(double seconds)
        {
            timeLimit_ = seconds;
        }
        double timeLimit() const
        {
            return timeLimit_;
        }
        /** An evaluation was refused because the time limit was reached (not the evaluation budget). */
        bool stoppedByTimeLimit() const
        {
            return stoppedByTimeLimit_;
        }

        /** Called after every evaluation (progress display, streaming logs). */
        void setListener(Listener listener)
        {
            listener_ = std::move(listener);
        }

    private:
        void checkPoint(std::span<const double> x) const;

        const Problem &problem_;
        std::size_t budget_;
        std::vector<double> trace_;
        std::vector<double> bestX_;
        Evaluation best_;
        Listener listener_;
        std::chrono::steady_clock::time_point start_;
        double timeLimit_ = 0.0;
        bool stoppedByTimeLimit_ = false;
    };
} // namespace junction
