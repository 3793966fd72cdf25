// CompositeRoadmap: the tensor product of the robots' lattices that dRRT* searches, without OMPL.

#include "PlanningFixtures.h"
#include "junction/planners/lattice/CompositeRoadmap.h"
#include "junction/planners/lattice/DefaultLattices.h"

#include <catch2/catch.hpp>

using namespace junction::planners;
using namespace junction::test;

TEST_CASE("composite roadmap: per-robot graphs, motions, steps and their conflicts", "[composite]")
{
    const Scenario s = crossScenario(2);
    const ObstacleMap map(s.map);
    const Lattices lattices = buildLattices(s, map, 3.0, 1.5, 0.1);
    CompositeRoadmap roadmap(lattices, s.robots, 0.1);
    REQUIRE(roadmap.robotCount() == 2);
    for (std::size_t i = 0; i < 2; ++i)
    {
        const LatticeRoadmap &lattice = *lattices[i];
        const CompositeRoadmap::RobotGraph &g = roadmap.graph(i);
        CHECK(g.position.size() == lattice.numVertices());
        CHECK(g.out.size() == lattice.numEdges());
        CHECK(g.in.size() == lattice.numEdges());
        CHECK(g.start == lattice.start());
        CHECK(g.goal == lattice.goal());
        CHECK(g.costToGo == lattice.costToGo());
        CHECK(roadmap.waitMotion(i, 3) == lattice.numEdges() + 3);
        for (std::uint32_t u = 0; u < g.position.size(); ++u)
            for (std::uint32_t k = g.firstOut[u]; k < g.firstOut[u + 1]; ++k)
            {
                std::uint32_t motion = 0;
                double length = 0.0;
                REQUIRE(roadmap.motionBetween(i, u, g.out[k].target, motion, length));
                CHECK(motion == g.out[k].motion);
                CHECK(length == g.out[k].length);
            }
        std::uint32_t motion = 0;
        double length = 1.0;
        CHECK(roadmap.motionBetween(i, g.start, g.start, motion, length)); // a wait is free
        CHECK(motion == roadmap.waitMotion(i, g.start));
        CHECK(length == 0.0);
        CHECK_FALSE(roadmap.motionBetween(i, g.goal, g.start, motion, length)); // lattices only go forward
    }

    // One step: both robots take their first out-edge from the start.
    const std::uint32_t from[2] = {roadmap.graph(0).start, roadmap.graph(1).start};
    const std::uint32_t to[2] = {roadmap.graph(0).out[roadmap.graph(0).firstOut[from[0]]].target,
                                 roadmap.graph(1).out[roadmap.graph(1).firstOut[from[1]]].target};
    CHECK(roadmap.adjacent(from, to));
    CHECK_FALSE(roadmap.adjacent(from, from)); // nobody moves
    std::vector<std::uint32_t> motions(2);
    const double cost = roadmap.stepCost(from, to, motions);
    CHECK(cost == Approx(roadmap.graph(0).out[roadmap.graph(0).firstOut[from[0]]].length +
                         roadmap.graph(1).out[roadmap.graph(1).firstOut[from[1]]].length));
    CHECK(roadmap.stepCost(to, from, motions) == -1.0);
    CHECK(roadmap.costToGo(from) == Approx(lattices[0]->costToGo()[from[0]] + lattices[1]->costToGo()[from[1]]));

    // The conflict cache is made on first use and dropped when the resolution is set.
    CHECK(roadmap.conflictStats().queries == 0);
    roadmap.stepCost(from, to, motions);
    const bool free = roadmap.stepFree(motions);
    CHECK(free == !roadmap.conflict(0, motions[0], 1, motions[1]));
    // stepFree asks only the pairs the broad phase leaves; conflict() always asks.
    CHECK(roadmap.conflictStats().queries + roadmap.conflictStats().pairsSkipped == 2);
    roadmap.setMaxStep(0.05);
    CHECK(roadmap.maxStep() == 0.05);
    CHECK(roadmap.conflictStats().queries == 0);
    CHECK_THROWS(roadmap.setMaxStep(0.0));
    CHECK_THROWS(CompositeRoadmap(lattices, {s.robots[0]}, 0.1)); // one lattice per robot
}
