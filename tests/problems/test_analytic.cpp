#include "junction/framework/Registry.h"
#include "junction/problems/AnalyticProblem.h"
#include "junction/problems/Builtins.h"

#include <catch2/catch.hpp>

using namespace junction;

namespace
{
    Registry<Problem> builtins()
    {
        Registry<Problem> registry("problem");
        registerBuiltinProblems(registry);
        return registry;
    }

    double at(const Problem &p, const std::vector<double> &x)
    {
        return p.evaluate(x).cost;
    }
} // namespace

TEST_CASE("every analytic function is zero at its optimum and positive elsewhere", "[analytic]")
{
    const auto registry = builtins();
    for (const char *name : {"sphere", "ellipsoid", "rosenbrock", "rastrigin", "ackley", "griewank"})
        for (const char *variant : {"", ",shift=true", ",rotate=true", ",shift=true,rotate=true"})
        {
            INFO(name << variant);
            const auto problem = registry.create(std::string(name) + ":dim=7" + variant);
            const auto &analytic = dynamic_cast<const problems::AnalyticProblem &>(*problem);
            std::vector<double> opt(analytic.optimum().data(), analytic.optimum().data() + 7);
            CHECK(problem->bounds().contains(opt));
            CHECK(at(*problem, opt) == Approx(0.0).margin(1e-9));
            std::vector<double> off = opt;
            off[3] += 0.37;
            CHECK(at(*problem, off) > 1e-3);
        }
}

TEST_CASE("known values of the unshifted functions", "[analytic]")
{
    const auto registry = builtins();
    const std::vector<double> ones(3, 1.0);
    CHECK(at(*registry.create("sphere:dim=3"), ones) == Approx(3.0));
    CHECK(at(*registry.create("ellipsoid:dim=3"), ones) == Approx(1.0 + 1e3 + 1e6));
    CHECK(at(*registry.create("rosenbrock:dim=3"), std::vector<double>(3, 0.0)) == Approx(2.0));
    CHECK(at(*registry.create("rastrigin:dim=3"), ones) == Approx(3.0));
    CHECK(at(*registry.create("ackley:dim=3"), std::vector<double>(3, 0.0)) == Approx(0.0).margin(1e-12));
    CHECK(at(*registry.create("griewank:dim=1"), std::vector<double>{1.0}) ==
          Approx(1.0 + 1.0 / 4000.0 - std::cos(1.0)));
}

TEST_CASE("rotation preserves distances to the optimum of the sphere", "[analytic]")
{
    const auto registry = builtins();
    const auto plain = registry.create("sphere:dim=5");
    const auto rotated = registry.create("sphere:dim=5,rotate=true,instance=4");
    const std::vector<double> x = {0.3, -1.2, 2.0, 0.7, -0.1};
    CHECK(at(*rotated, x) == Approx(at(*plain, x)));
    const auto rosen = registry.create("rosenbrock:dim=5,rotate=true,instance=4");
    CHECK(at(*rosen, x) != Approx(at(*registry.create("rosenbrock:dim=5"), x)));
}

TEST_CASE("instances are reproducible and distinct, bounds follow the bound parameter", "[analytic]")
{
    const auto registry = builtins();
    const auto a = registry.create("rastrigin:dim=4,shift=true,instance=2");
    const auto b = registry.create("rastrigin:dim=4,shift=true,instance=2");
    const auto c = registry.create("rastrigin:dim=4,shift=true,instance=3");
    const std::vector<double> x = {0.5, 0.5, 0.5, 0.5};
    CHECK(at(*a, x) == at(*b, x));
    CHECK(at(*a, x) != at(*c, x));
    const auto g = registry.create("griewank:dim=2,bound=600");
    CHECK(g->bounds().lower == std::vector<double>{-600.0, -600.0});
    CHECK(g->dimension() == 2);
    CHECK(a->name().rfind("rastrigin:", 0) == 0);
}
