#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <catch2/catch.hpp>

using namespace junction::planners;
using namespace junction::problems;

TEST_CASE("dRRT* solves paper-1 .. paper-9 at b = 3, h = 1.5 for every robot", "[drrt][suite]")
{
    for (int k = 1; k <= 9; ++k)
    {
        const Scenario s = resolveScenario("paper-" + std::to_string(k));
        REQUIRE(s.robots.size() == std::size_t(k) + 1); // the paper's instances: 2 .. 10 robots
        const LatticePipeline planner(s, {});
        std::vector<double> x;
        for (std::size_t i = 0; i < s.robots.size(); ++i)
        {
            x.push_back(3.0);
            x.push_back(1.5);
        }
        for (std::uint64_t seed = 1; seed <= 3; ++seed)
        {
            const LatticePlan plan = planner.plan(x, seed);
            INFO(s.name << " seed " << seed << ": " << plan.validation.reason);
            CHECK(plan.solved);
            if (!plan.solved)
                continue;
            CHECK(plan.validation.valid);
            CHECK(plan.cost >= plan.lowerBound - 1e-9);
            CHECK(plan.cost == Approx(plan.validation.totalLength));
            CHECK(plan.validation.minClearance > 0.0);
            CHECK(plan.iterations <= 500);
        }
    }
}
