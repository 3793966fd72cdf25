#include "junction/framework/ObservedProblem.h"
#include "junction/framework/Optimizer.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace junction;

namespace
{
    /** f(x) = sum x_j, NaN where x_0 > 0.5, counting how often it really ran. */
    class CountingProblem : public Problem
    {
    public:
        CountingProblem()
          : bounds_{{0.0, 0.0}, {1.0, 1.0}}
        {
        }
        std::string name() const override
        {
            return "counting";
        }
        const Bounds &bounds() const override
        {
            return bounds_;
        }
        Evaluation evaluate(std::span<const double> x) const override
        {
            ++calls;
            Evaluation e;
            e.cost = x[0] > 0.5 ? std::numeric_limits<double>::quiet_NaN() : x[0] + x[1];
            e.metrics["first"] = x[0];
            return e;
        }
        mutable int calls = 0;

    private:
        Bounds bounds_;
    };

    /** Evaluates forever: only the observer stops it. */
    class Greedy : public Optimizer
    {
    public:
        Greedy()
          : Optimizer(ParamSet("greedy"))
        {
        }

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override
        {
            for (;;)
            {
                const double x[2] = {rng.uniform(), rng.uniform()};
                problem.evaluate(x);
            }
        }
    };
} // namespace

TEST_CASE("the budget is enforced exactly: evaluations past it are refused, never run", "[observer]")
{
    CountingProblem problem;
    ObservedProblem observed(problem, 3);
    const double x[2] = {0.1, 0.2};
    for (int k = 0; k < 3; ++k)
        observed.evaluate(x);
    CHECK(observed.exhausted());
    CHECK_THROWS_AS(observed.evaluate(x), BudgetExhausted);
    CHECK(problem.calls == 3);
    CHECK(observed.evaluations() == 3);
}

TEST_CASE("points outside the bounds or of the wrong size are rejected before evaluation", "[observer]")
{
    CountingProblem problem;
    ObservedProblem observed(problem, 10);
    const double outside[2] = {0.2, 1.0000001};
    const double nan[2] = {std::nan(""), 0.0};
    const double shortPoint[1] = {0.2};
    try
    {
        observed.evaluate(outside);
        FAIL("no error");
    }
    catch (const OutOfBounds &e)
    {
        CHECK(std::string(e.what()).find("x[1] = 1.0000001 is outside the bounds [0, 1]") != std::string::npos);
    }
    CHECK_THROWS_AS(observed.evaluate(nan), OutOfBounds);
    CHECK_THROWS_AS(observed.evaluate(shortPoint), OutOfBounds);
    CHECK(problem.calls == 0);
    CHECK(observed.evaluations() == 0);
    const double corner[2] = {1.0, 0.0}; // bounds are inclusive
    observed.evaluate(corner);
    CHECK(observed.evaluations() == 1);
}

TEST_CASE("NaN costs count as worst and the trace is best-so-far", "[observer]")
{
    CountingProblem problem;
    ObservedProblem observed(problem, 10);
    const double bad[2] = {0.9, 0.0};
    const double mid[2] = {0.3, 0.3};
    const double good[2] = {0.1, 0.1};
    CHECK(std::isinf(observed.evaluate(bad)));
    CHECK_FALSE(observed.best().feasible);
    CHECK(observed.evaluate(mid) == Approx(0.6));
    CHECK(observed.evaluate(bad) == std::numeric_limits<double>::infinity());
    CHECK(observed.evaluate(good) == Approx(0.2));
    observed.evaluate(mid);
    const std::vector<double> expected = {std::numeric_limits<double>::infinity(), 0.6, 0.6, 0.2, 0.2};
    REQUIRE(observed.trace().size() == expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k)
        CHECK(observed.trace()[k] == Approx(expected[k]));
    CHECK(observed.bestX() == std::vector<double>{0.1, 0.1});
    CHECK(observed.best().metrics.at("first") == 0.1);
    CHECK(observed.elapsedSeconds() >= 0.0);
}

TEST_CASE("minimize ends an optimizer that runs into the budget and reports the best point", "[observer]")
{
    CountingProblem problem;
    ObservedProblem observed(problem, 50);
    Rng rng(7);
    const OptimizationResult result = Greedy().minimize(observed, rng);
    CHECK(result.evaluations == 50);
    CHECK(problem.calls == 50);
    CHECK(result.cost == observed.bestCost());
    CHECK(result.x == observed.bestX());
    CHECK(result.feasible);
}

TEST_CASE("the listener sees every evaluation", "[observer]")
{
    CountingProblem problem;
    ObservedProblem observed(problem, 5);
    std::size_t seen = 0;
    observed.setListener([&](const ObservedProblem &p) { seen = p.evaluations(); });
    const double x[2] = {0.1, 0.1};
    observed.evaluate(x);
    observed.evaluate(x);
    CHECK(seen == 2);
}

TEST_CASE("the time limit ends a search as a spent budget would, keeping the best so far", "[observer]")
{
    CountingProblem problem;
    // A budget far beyond what 50 ms allows: only the time limit can end the search.
    ObservedProblem observed(problem, std::size_t(1) << 40);
    observed.setTimeLimit(0.05);
    Rng rng(7);
    const OptimizationResult result = Greedy().minimize(observed, rng);
    CHECK(observed.stoppedByTimeLimit());
    CHECK(observed.elapsedSeconds() >= 0.05);
    CHECK(result.evaluations > 0);
    CHECK(result.evaluations == static_cast<std::size_t>(problem.calls)); // the refused one never ran
    CHECK(result.cost == observed.bestCost());
    // Without a limit the budget ends it, and the flag stays down.
    ObservedProblem budgeted(problem, 10);
    Greedy().minimize(budgeted, rng);
    CHECK_FALSE(budgeted.stoppedByTimeLimit());
}
