// NLopt-specific guarantees of NloptOptimizer; the generic contract is in test_conformance.cpp.

#include "DeTestSupport.h"
#include "junction/framework/ObservedProblem.h"
#include "junction/optimizers/Builtins.h"

#include <catch2/catch.hpp>
#include <stdexcept>
#include <thread>

using namespace junction;

namespace
{
    /** Shifted sphere on [-5, 5]^n that can throw on a chosen call. */
    class Sphere : public Problem
    {
    public:
        explicit Sphere(std::size_t n, std::size_t throwOnCall = 0)
          : bounds_{std::vector<double>(n, -5.0), std::vector<double>(n, 5.0)}
          , throwOnCall_(throwOnCall)
        {
        }
        std::string name() const override
        {
            return "sphere";
        }
        const Bounds &bounds() const override
        {
            return bounds_;
        }
        Evaluation evaluate(std::span<const double> x) const override
        {
            if (++calls == throwOnCall_)
                throw std::domain_error("problem failed on purpose");
            Evaluation e;
            for (std::size_t j = 0; j < x.size(); ++j)
                e.cost += (x[j] - 1.25 + 0.1 * double(j)) * (x[j] - 1.25 + 0.1 * double(j));
            points.emplace_back(x.begin(), x.end());
            return e;
        }
        ThreadSafety threadSafety() const override
        {
            return ThreadSafety::None;
        }

        mutable std::size_t calls = 0;
        mutable std::vector<std::vector<double>> points;

    private:
        Bounds bounds_;
        std::size_t throwOnCall_;
    };

    using test::optimizers;

    const std::vector<std::string> nloptNames = {"nlopt.direct-l", "nlopt.direct-l-rand", "nlopt.crs2-lm",
                                                 "nlopt.isres",    "nlopt.esch",          "nlopt.mlsl-lds",
                                                 "nlopt.cobyla",   "nlopt.bobyqa",        "nlopt.newuoa-bound",
                                                 "nlopt.praxis",   "nlopt.neldermead",    "nlopt.sbplx"};

    std::vector<double> runTrace(const std::string &spec, const Problem &problem, std::size_t budget,
                                 std::uint64_t seed)
    {
        const auto optimizer = test::optimizers().create(spec);
        ObservedProblem observed(problem, budget);
        Rng rng(seed);
        optimizer->minimize(observed, rng);
        return observed.trace();
    }
} // namespace

TEST_CASE("nlopt: every algorithm is registered with a description", "[nlopt]")
{
    for (const auto &name : nloptNames)
    {
        INFO(name);
        REQUIRE(test::optimizers().contains(name));
        CHECK(!test::optimizers().entry(name).description.empty());
    }
}

TEST_CASE("nlopt: the whole budget is used, also by methods that converge early", "[nlopt]")
{
    const Sphere problem(3);
    const double randomSearch = runTrace("random-search", problem, 3000, 1).back();
    for (const auto &name : nloptNames)
    {
        INFO(name);
        const auto optimizer = test::optimizers().create(name);
        ObservedProblem observed(problem, 3000);
        Rng rng(1);
        const OptimizationResult result = optimizer->minimize(observed, rng);
        CHECK(result.evaluations == 3000);
        CHECK(result.cost < randomSearch);
    }
}

TEST_CASE("nlopt: without restarts a converged local method stops before the budget", "[nlopt]")
{
    const Sphere problem(3);
    for (const char *name : {"nlopt.cobyla", "nlopt.bobyqa", "nlopt.neldermead", "nlopt.sbplx", "nlopt.praxis"})
    {
        INFO(name);
        const auto optimizer = test::optimizers().create(std::string(name) + ":restarts=false");
        ObservedProblem observed(problem, 3000);
        Rng rng(1);
        const OptimizationResult result = optimizer->minimize(observed, rng);
        CHECK(result.evaluations < 3000);
        CHECK(result.cost < 1e-6);
    }
}

TEST_CASE("nlopt: the budget holds where NLopt overshoots maxeval", "[nlopt]")
{
    // CRS2 with a small population overshoots maxeval (524 evaluations at maxeval = 500 in NLopt 2.7.1).
    const Sphere problem(3);
    const auto optimizer = test::optimizers().create("nlopt.crs2-lm:population=4,restarts=false");
    ObservedProblem observed(problem, 500);
    Rng rng(3);
    const OptimizationResult result = optimizer->minimize(observed, rng);
    CHECK(result.evaluations == 500);
    CHECK(problem.calls == 500);
}

TEST_CASE("nlopt: dimension limits are errors before any evaluation", "[nlopt]")
{
    auto expectRejected = [](const std::string &spec, std::size_t n, const std::string &why)
    {
        INFO(spec << " on " << n << " variables");
        const Sphere problem(n);
        ObservedProblem observed(problem, 100);
        Rng rng(1);
        const auto optimizer = test::optimizers().create(spec);
        CHECK_THROWS_WITH(optimizer->minimize(observed, rng),
                          Catch::Contains(why) && Catch::Contains(spec.substr(0, spec.find(':'))));
        CHECK(problem.calls == 0);
    };
    expectRejected("nlopt.newuoa-bound", 1, "needs at least 2");
    expectRejected("nlopt.mlsl-lds:local=newuoa-bound", 1, "local optimizer newuoa-bound needs at least 2");
    expectRejected("nlopt.crs2-lm:population=3", 3, "population=3 is below n + 1 = 4");
    expectRejected("nlopt.mlsl-lds", 1112, "at most 1111 dimensions");

    // BOBYQA runs on one variable in NLopt 2.7.1 (checked: it converges to the minimum).
    const Sphere line(1);
    ObservedProblem observed(line, 200);
    Rng rng(1);
    CHECK(test::optimizers().create("nlopt.bobyqa")->minimize(observed, rng).cost < 1e-8);
}

TEST_CASE("nlopt: an exception of the problem crosses NLopt with its type and message", "[nlopt]")
{
    for (const auto &name : nloptNames)
    {
        INFO(name);
        const Sphere problem(3, 25);
        ObservedProblem observed(problem, 1000);
        Rng rng(1);
        const auto optimizer = test::optimizers().create(name);
        CHECK_THROWS_AS(optimizer->minimize(observed, rng), std::domain_error);
        CHECK(problem.calls == 25); // NLopt stopped at once: no further evaluation
    }
}

TEST_CASE("nlopt: isStochastic follows the algorithm and the start parameters", "[nlopt]")
{
    auto stochastic = [](const std::string &spec) { return test::optimizers().create(spec)->isStochastic(); };
    CHECK_FALSE(stochastic("nlopt.direct-l"));
    CHECK(stochastic("nlopt.direct-l-rand"));
    CHECK(stochastic("nlopt.cobyla"));
    CHECK_FALSE(stochastic("nlopt.cobyla:start=centre,restarts=false"));
    CHECK(stochastic("nlopt.cobyla:start=centre,restarts=true"));
    CHECK(stochastic("nlopt.praxis:start=centre,restarts=false")); // PRAXIS draws from NLopt's generator
    CHECK_FALSE(stochastic("nlopt.mlsl-lds:start=centre,restarts=false"));
    CHECK(stochastic("nlopt.mlsl-lds:start=centre,restarts=false,local=praxis"));
    CHECK(stochastic("nlopt.isres:start=centre,restarts=false"));

    // A deterministic configuration really ignores the seed.
    const Sphere problem(4);
    CHECK(runTrace("nlopt.cobyla:start=centre,restarts=false", problem, 500, 1) ==
          runTrace("nlopt.cobyla:start=centre,restarts=false", problem, 500, 2));
    CHECK(runTrace("nlopt.mlsl-lds:start=centre,restarts=false", problem, 500, 1) ==
          runTrace("nlopt.mlsl-lds:start=centre,restarts=false", problem, 500, 2));
}

TEST_CASE("nlopt: start=centre starts local methods at the box centre", "[nlopt]")
{
    for (const char *name : {"nlopt.cobyla", "nlopt.bobyqa", "nlopt.neldermead", "nlopt.sbplx", "nlopt.praxis"})
    {
        INFO(name);
        const Sphere problem(3);
        ObservedProblem observed(problem, 50);
        Rng rng(1);
        test::optimizers().create(std::string(name) + ":start=centre")->minimize(observed, rng);
        REQUIRE(!problem.points.empty());
        CHECK(problem.points.front() == std::vector<double>(3, 0.0));
    }
}

TEST_CASE("nlopt: concurrent runs give the same traces as serial runs", "[nlopt]")
{
    // Stochastic runs seed NLopt's process-wide generator; the mutex keeps concurrent runs apart.
    const std::vector<std::string> specs = {"nlopt.crs2-lm", "nlopt.isres", "nlopt.praxis", "nlopt.cobyla"};
    std::vector<std::vector<double>> serial;
    for (const auto &spec : specs)
        serial.push_back(runTrace(spec, Sphere(5), 2000, 11));
    std::vector<std::vector<double>> concurrent(specs.size());
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < specs.size(); ++i)
        threads.emplace_back([&, i] { concurrent[i] = runTrace(specs[i], Sphere(5), 2000, 11); });
    for (auto &t : threads)
        t.join();
    for (std::size_t i = 0; i < specs.size(); ++i)
    {
        INFO(specs[i]);
        CHECK(concurrent[i] == serial[i]);
    }
}

TEST_CASE("nlopt: every local optimizer of MLSL runs", "[nlopt]")
{
    const Sphere problem(3);
    const ParamSet params = test::optimizers().parameters("nlopt.mlsl-lds");
    for (const auto &spec : params.specs())
        if (spec.name == "local")
            for (const auto &local : spec.choices)
            {
                INFO(local);
                ObservedProblem observed(problem, 1500);
                Rng rng(2);
                const auto result = test::optimizers().create("nlopt.mlsl-lds:local=" + local)->minimize(observed, rng);
                CHECK(result.evaluations == 1500);
                CHECK(result.cost < 1e-3);
            }
}
