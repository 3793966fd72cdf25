// The optimizer conformance suite: every optimizer registered by registerBuiltinOptimizers must pass
// every check here. New built-ins are picked up automatically; plugins have their own test.

#include "DeTestSupport.h"
#include "junction/framework/ObservedProblem.h"
#include "junction/framework/Optimizer.h"
#include "junction/framework/Registry.h"
#include "junction/optimizers/Builtins.h"
#include "junction/problems/Builtins.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

using namespace junction;

namespace
{
    using CostFunction = std::function<double(std::span<const double>)>;

    /** A problem that records every point it is asked to evaluate, before any check of its own. */
    class RecordingProblem : public Problem
    {
    public:
        RecordingProblem(Bounds bounds, CostFunction cost)
          : bounds_(std::move(bounds))
          , cost_(std::move(cost))
        {
        }
        std::string name() const override
        {
            return "recording";
        }
        const Bounds &bounds() const override
        {
            return bounds_;
        }
        Evaluation evaluate(std::span<const double> x) const override
        {
            points.emplace_back(x.begin(), x.end());
            Evaluation e;
            e.cost = cost_(x);
            return e;
        }
        ThreadSafety threadSafety() const override
        {
            return ThreadSafety::None;
        }

        mutable std::vector<std::vector<double>> points;

    private:
        Bounds bounds_;
        CostFunction cost_;
    };

    using test::optimizers;

    const Registry<Problem> &problems()
    {
        static const Registry<Problem> registry = []
        {
            Registry<Problem> r("problem");
            registerBuiltinProblems(r);
            return r;
        }();
        return registry;
    }

    std::vector<std::string> optimizerNames()
    {
        std::vector<std::string> names;
        for (const auto *entry : test::optimizers().entries())
            names.push_back(entry->name);
        return names;
    }

    Bounds box(std::size_t n, double lower, double upper)
    {
        return {std::vector<double>(n, lower), std::vector<double>(n, upper)};
    }

    double squaredDistance(std::span<const double> x, const std::vector<double> &c)
    {
        double s = 0.0;
        for (std::size_t j = 0; j < x.size(); ++j)
            s += (x[j] - c[j]) * (x[j] - c[j]);
        return s;
    }

    struct Run
    {
        OptimizationResult result;
        std::vector<double> trace;
        std::vector<std::vector<double>> points;
    };

    Run run(const Optimizer &optimizer, const RecordingProblem &problem, std::size_t budget, std::uint64_t seed)
    {
        problem.points.clear();
        ObservedProblem observed(problem, budget);
        Rng rng(seed);
        Run out;
        out.result = optimizer.minimize(observed, rng);
        out.trace = observed.trace();
        out.points = problem.points;
        return out;
    }

    bool allInside(const std::vector<std::vector<double>> &points, const Bounds &bounds)
    {
        return std::all_of(points.begin(), points.end(), [&](const auto &x) { return bounds.contains(x); });
    }

    std::string formatDouble(double v)
    {
        std::ostringstream out;
        out.precision(17);
        out << v;
        return out.str();
    }

    /** Values a parameter of this spec must reject: malformed text and values just out of range. */
    std::vector<std::string> badValues(const ParamSpec &spec)
    {
        constexpr double maxExact = 9007199254740992.0; // 2^53: integers beyond are not distinct doubles
        std::vector<std::string> bad;
        switch (spec.type)
        {
        case ParamType::Real:
            bad = {"abc", "", "nan", "1e999"};
            if (spec.upper < std::numeric_limits<double>::max() / 2)
                bad.push_back(formatDouble(spec.upper + std::max(1.0, std::abs(spec.upper))));
            if (spec.lower > -std::numeric_limits<double>::max() / 2)
                bad.push_back(formatDouble(spec.lower - std::max(1.0, std::abs(spec.lower))));
            break;
        case ParamType::Integer:
            bad = {"abc", "", "1.5"};
            if (spec.upper < maxExact)
                bad.push_back(formatDouble(spec.upper + 1));
            if (spec.lower > -maxExact)
                bad.push_back(formatDouble(spec.lower - 1));
            break;
        case ParamType::Boolean:
            bad = {"maybe", "", "2"};
            break;
        case ParamType::Choice:
            bad = {"no-such-choice", ""};
            break;
        case ParamType::NameOrPath:
            bad = {""};
            break;
        }
        return bad;
    }

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        const std::size_t m = v.size() / 2;
        return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
    }

    constexpr std::size_t comparisonSeeds = 11;
    constexpr std::size_t comparisonBudget = 10000;

    std::shared_ptr<Problem> comparisonProblem(const std::string &function, std::size_t seed)
    {
        return problems().create(function + ":dim=10,shift=true,instance=" + std::to_string(seed));
    }

    /** Median over the seeds of the best cost after the full budget; instance = seed. */
    double medianBest(const std::string &optimizerName, const std::string &function)
    {
        const auto optimizer = test::optimizers().create(optimizerName);
        std::vector<double> best;
        for (std::size_t seed = 1; seed <= comparisonSeeds; ++seed)
        {
            const auto problem = comparisonProblem(function, seed);
            ObservedProblem observed(*problem, comparisonBudget);
            Rng rng(seed);
            best.push_back(optimizer->minimize(observed, rng).cost);
        }
        return median(best);
    }

    /** How many of the seeds' runs end below target. A run stops as soon as its best is below the
        target: the best-so-far never rises, so that is exactly "the best after the full budget is
        below the target". The median of 11 runs is below the target iff at least 6 runs are, so the
        comparison is the full-budget one, only faster (NEWUOA-BOUND needs ~3 ms per evaluation). */
    std::size_t runsBelow(const std::string &optimizerName, const std::string &function, double target)
    {
        const auto optimizer = test::optimizers().create(optimizerName);
        std::size_t below = 0;
        for (std::size_t seed = 1; seed <= comparisonSeeds; ++seed)
        {
            const auto problem = comparisonProblem(function, seed);
            ObservedProblem observed(*problem, comparisonBudget);
            observed.setListener(
                [target](const ObservedProblem &p)
                {
                    if (p.bestCost() < target)
                        throw BudgetExhausted("target reached");
                });
            Rng rng(seed);
            if (optimizer->minimize(observed, rng).cost < target)
                ++below;
        }
        return below;
    }
} // namespace

TEST_CASE("conformance: every optimizer stays within the budget", "[conformance]")
{
    const std::vector<double> centre = {0.3, -0.2, 0.1, 0.7, -1.1};
    const RecordingProblem problem(box(5, -2.0, 3.0),
                                   [&](std::span<const double> x) { return squaredDistance(x, centre); });
    for (const auto &name : optimizerNames())
        DYNAMIC_SECTION(name)
        {
            const auto optimizer = test::optimizers().create(name);
            for (std::size_t budget : {1, 2, 3, 17, 400})
            {
                INFO("budget " << budget);
                Run r;
                REQUIRE_NOTHROW(r = run(*optimizer, problem, budget, 5));
                CHECK(r.result.evaluations <= budget);
                CHECK(r.points.size() == r.result.evaluations);
                CHECK(r.trace.size() == r.result.evaluations);
            }
        }
}

TEST_CASE("conformance: every optimizer evaluates only inside the bounds", "[conformance]")
{
    // An uneven box whose unconstrained optimum lies outside it: the search presses on the bounds.
    const Bounds bounds{{-1.0, 0.5, 2.0, -10.0, 0.0, -3.0}, {3.0, 5.0, 2.5, -9.0, 1e-3, 30.0}};
    const std::vector<double> outside = {4.0, -1.0, 2.2, -20.0, 1.0, 100.0};
    const RecordingProblem problem(bounds, [&](std::span<const double> x) { return squaredDistance(x, outside); });
    for (const auto &name : optimizerNames())
        DYNAMIC_SECTION(name)
        {
            const auto optimizer = test::optimizers().create(name);
            Run r;
            REQUIRE_NOTHROW(r = run(*optimizer, problem, 800, 3));
            CHECK(!r.points.empty());
            CHECK(allInside(r.points, bounds));
        }
}

TEST_CASE("conformance: the same seed gives the same trace", "[conformance]")
{
    const auto rastrigin = problems().create("rastrigin:dim=4,shift=true");
    const RecordingProblem problem(rastrigin->bounds(),
                                   [&](std::span<const double> x) { return rastrigin->evaluate(x).cost; });
    for (const auto &name : optimizerNames())
        DYNAMIC_SECTION(name)
        {
            const auto optimizer = test::optimizers().create(name);
            const Run a = run(*optimizer, problem, 700, 42);
            const Run b = run(*optimizer, problem, 700, 42);
            CHECK(a.points == b.points);
            CHECK(a.trace == b.trace);
            CHECK(a.result.x == b.result.x);
        }
}

TEST_CASE("conformance: different seeds differ exactly for stochastic optimizers", "[conformance]")
{
    const auto rastrigin = problems().create("rastrigin:dim=4,shift=true");
    const RecordingProblem problem(rastrigin->bounds(),
                                   [&](std::span<const double> x) { return rastrigin->evaluate(x).cost; });
    for (const auto &name : optimizerNames())
        DYNAMIC_SECTION(name)
        {
            const auto optimizer = test::optimizers().create(name);
            const Run a = run(*optimizer, problem, 700, 1);
            const Run b = run(*optimizer, problem, 700, 2);
            INFO("isStochastic() = " << optimizer->isStochastic());
            if (optimizer->isStochastic())
                CHECK(a.points != b.points);
            else
                CHECK(a.points == b.points);
        }
}

TEST_CASE("conformance: NaN and infinite costs are survived", "[conformance]")
{
    // Finite on a part of the box only; the observer turns NaN and -inf into +inf.
    const std::vector<double> centre = {0.2, 0.4, -0.3, 0.1};
    const RecordingProblem problem(box(4, -2.0, 2.0),
                                   [&](std::span<const double> x)
                                   {
                                       if (x[0] > 0.6)
                                           return std::numeric_limits<double>::quiet_NaN();
                                       if (x[1] < -1.0)
                                           return std::numeric_limits<double>::infinity();
                                       if (x[2] > 1.0)
                                           return -std::numeric_limits<double>::infinity();
                                       return squaredDistance(x, centre);
                                   });
    for (const auto &name : optimizerNames())
        DYNAMIC_SECTION(name)
        {
            const auto optimizer = test::optimizers().create(name);
            Run r;
            REQUIRE_NOTHROW(r = run(*optimizer, problem, 600, 9));
            CHECK(r.result.evaluations <= 600);
            CHECK(r.points.size() == r.result.evaluations);
            CHECK(allInside(r.points, problem.bounds()));
            CHECK(std::isfinite(r.result.cost));
        }
}

TEST_CASE("conformance: every declared parameter rejects bad values by name", "[conformance]")
{
    for (const auto &name : optimizerNames())
        DYNAMIC_SECTION(name)
        {
            const ParamSet params = test::optimizers().parameters(name);
            for (const auto &spec : params.specs())
                for (const auto &bad : badValues(spec))
                {
                    INFO(name << ":" << spec.name << "='" << bad << "'");
                    bool rejected = false;
                    try
                    {
                        test::optimizers().create(Spec{name, {{spec.name, bad}}});
                    }
                    catch (const ParamError &e)
                    {
                        rejected = true;
                        CHECK_THAT(std::string(e.what()), Catch::Contains(spec.name));
                    }
                    CHECK(rejected);
                }
            CHECK_THROWS_AS(test::optimizers().create(Spec{name, {{"no_such_parameter", "1"}}}), ParamError);
            // The defaults themselves are valid and build an optimizer.
            CHECK_NOTHROW(test::optimizers().create(name));
        }
}

TEST_CASE("conformance: every optimizer beats random search on 10-D sphere and Rosenbrock", "[conformance]")
{
    static const std::map<std::string, double> randomSearch = {
        {"sphere", medianBest("random-search", "sphere")}, {"rosenbrock", medianBest("random-search", "rosenbrock")}};
    for (const auto &name : optimizerNames())
    {
        if (name == "random-search")
            continue;
        DYNAMIC_SECTION(name)
        {
            for (const auto &[function, baseline] : randomSearch)
            {
                const std::size_t below = runsBelow(name, function, baseline);
                INFO(function << ": " << below << " of " << comparisonSeeds << " runs end below random search's median "
                              << baseline << " at " << comparisonBudget << " evaluations");
                CHECK(2 * below > comparisonSeeds); // i.e. the median is below random search's median
            }
        }
    }
}
