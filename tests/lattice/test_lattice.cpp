#include "PlanningFixtures.h"
#include "junction/planners/lattice/LatticeRoadmap.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <map>

using namespace junction::planners;
using namespace junction::test;

namespace
{
    std::map<LatticeEdgeKind, int> kindCounts(const LatticeRoadmap &lattice)
    {
        std::map<LatticeEdgeKind, int> counts;
        for (const auto &e : boost::make_iterator_range(boost::edges(lattice.graph())))
            ++counts[lattice.graph()[e].kind];
        return counts;
    }
} // namespace

TEST_CASE("reference path: arc length, points and tangents", "[lattice]")
{
    const ReferencePath path({{0, 0}, {3, 0}, {3, 4}});
    CHECK(path.length() == Approx(7.0));
    CHECK(path.point(1.5).x == Approx(1.5));
    CHECK(path.point(5.0).y == Approx(2.0));
    CHECK(path.heading(1.0) == Approx(0.0));
    CHECK(path.heading(3.0) == Approx(std::numbers::pi / 2)); // a corner takes the next segment
    CHECK(path.point(-1.0).x == Approx(0.0));
    CHECK(path.point(99.0).y == Approx(4.0));
    CHECK_THROWS_AS(ReferencePath({{1, 1}}), std::invalid_argument);
    CHECK_THROWS_AS(ReferencePath({{1, 1}, {1, 1}}), std::invalid_argument);
}

TEST_CASE("lattice on a straight path: counts, the nine edge kinds, poses", "[lattice]")
{
    const Scenario s = straightScenario();
    const RobotSpec &robot = s.robots[0];
    const ReferencePath path(robot.reference);
    const ObstacleMap map(s.map);
    // L = 56, b = 3: R = 1 + ceil(18.67) = 20 points, 19 segments.
    const LatticeRoadmap lattice(robot, path, 3.0, 1.5, map, 0.1);
    REQUIRE(lattice.points() == 20);
    CHECK(lattice.spacing() == Approx(56.0 / 19));
    CHECK(lattice.spacing() <= 3.0);
    CHECK(lattice.numVertices() == 3 * 20 - 2);
    CHECK(lattice.numEdges() == 5 * 19 + 4 * 18);
    CHECK(lattice.droppedVertices() == 0);
    CHECK(lattice.droppedEdges() == 0);

    const auto counts = kindCounts(lattice);
    REQUIRE(counts.size() == 9);
    for (auto kind : {LatticeEdgeKind::OnOn, LatticeEdgeKind::OnAbove, LatticeEdgeKind::OnBelow,
                      LatticeEdgeKind::AboveOn, LatticeEdgeKind::BelowOn})
        CHECK(counts.at(kind) == 19);
    for (auto kind : {LatticeEdgeKind::AboveAbove, LatticeEdgeKind::BelowBelow, LatticeEdgeKind::OnAboveNext,
                      LatticeEdgeKind::OnBelowNext})
        CHECK(counts.at(kind) == 18);

    const LatticeGraph &g = lattice.graph();
    const double spacing = lattice.spacing();
    // Start and goal exactly; apexes at mid-segment, +h on the left normal (north), -h below.
    CHECK(g[lattice.start()].pose.x == robot.start.x);
    CHECK(g[lattice.start()].pose.y == robot.start.y);
    CHECK(g[lattice.goal()].pose.x == robot.goal.x);
    CHECK(g[lattice.goal()].pose.y == robot.goal.y);
    for (const auto v : boost::make_iterator_range(boost::vertices(g)))
    {
        const LatticeVertex &lv = g[v];
        CHECK(lv.pose.theta == Approx(0.0).margin(1e-12));
        switch (lv.row)
        {
        case LatticeRow::On:
            CHECK(lv.pose.x == Approx(2.0 + lv.index * spacing));
            CHECK(lv.pose.y == Approx(30.0));
            break;
        case LatticeRow::Above:
            CHECK(lv.pose.x == Approx(2.0 + (lv.index + 0.5) * spacing));
            CHECK(lv.pose.y == Approx(31.5));
            break;
        case LatticeRow::Below:
            CHECK(lv.pose.x == Approx(2.0 + (lv.index + 0.5) * spacing));
            CHECK(lv.pose.y == Approx(28.5));
            break;
        }
    }
    // Every edge goes forward, with the length of its segment, and matches its kind.
    for (const auto &e : boost::make_iterator_range(boost::edges(g)))
    {
        const LatticeVertex &a = g[boost::source(e, g)];
        const LatticeVertex &b = g[boost::target(e, g)];
        CHECK(b.station > a.station);
        CHECK(g[e].length == Approx(std::hypot(b.pose.x - a.pose.x, b.pose.y - a.pose.y)));
        const int advance = b.index - a.index;
        switch (g[e].kind)
        {
        case LatticeEdgeKind::OnOn:
            CHECK((a.row == LatticeRow::On && b.row == LatticeRow::On && advance == 1));
            break;
        case LatticeEdgeKind::OnAbove:
            CHECK((a.row == LatticeRow::On && b.row == LatticeRow::Above && advance == 0));
            break;
        case LatticeEdgeKind::OnBelow:
            CHECK((a.row == LatticeRow::On && b.row == LatticeRow::Below && advance == 0));
            break;
        case LatticeEdgeKind::AboveOn:
            CHECK((a.row == LatticeRow::Above && b.row == LatticeRow::On && advance == 1));
            break;
        case LatticeEdgeKind::BelowOn:
            CHECK((a.row == LatticeRow::Below && b.row == LatticeRow::On && advance == 1));
            break;
        case LatticeEdgeKind::AboveAbove:
            CHECK((a.row == LatticeRow::Above && b.row == LatticeRow::Above && advance == 1));
            break;
        case LatticeEdgeKind::BelowBelow:
            CHECK((a.row == LatticeRow::Below && b.row == LatticeRow::Below && advance == 1));
            break;
        case LatticeEdgeKind::OnAboveNext:
            CHECK((a.row == LatticeRow::On && b.row == LatticeRow::Above && advance == 1));
            break;
        case LatticeEdgeKind::OnBelowNext:
            CHECK((a.row == LatticeRow::On && b.row == LatticeRow::Below && advance == 1));
            break;
        }
    }
    // The cost-to-go of the start is the straight length (the q chain).
    CHECK(lattice.costToGo()[lattice.start()] == Approx(56.0));
    CHECK(lattice.costToGo()[lattice.goal()] == 0.0);
}

TEST_CASE("lattice: R = 1 + ceil(L / b) at exact multiples and for one segment", "[lattice]")
{
    Scenario s = straightScenario();
    s.robots[0] = straightRobot("r1", {2.0, 30.0}, {32.0, 30.0}); // L = 30
    const ReferencePath path(s.robots[0].reference);
    const ObstacleMap map(s.map);
    CHECK(LatticeRoadmap(s.robots[0], path, 3.0, 1.0, map, 0.1).points() == 11);
    CHECK(LatticeRoadmap(s.robots[0], path, 2.9, 1.0, map, 0.1).points() == 12);
    const LatticeRoadmap one(s.robots[0], path, 40.0, 1.0, map, 0.1);
    CHECK(one.points() == 2);
    CHECK(one.numVertices() == 4);
    CHECK(one.numEdges() == 5);
}

TEST_CASE("lattice: vertices and edges that are invalid on the map are dropped", "[lattice]")
{
    Scenario s = straightScenario();
    // A block just above the path: the above-row apexes with h = 2 hit it, the q row does not.
    s.map.obstacles = {{{20, 31.2}, {40, 31.2}, {40, 40}, {20, 40}}};
    const ReferencePath path(s.robots[0].reference);
    const ObstacleMap map(s.map);
    const LatticeRoadmap lattice(s.robots[0], path, 3.0, 2.0, map, 0.1);
    CHECK(lattice.droppedVertices() > 0);
    CHECK(lattice.droppedEdges() > 0);
    for (const auto v : boost::make_iterator_range(boost::vertices(lattice.graph())))
        CHECK(map.isValid(s.robots[0].footprint(lattice.vertex(v).pose)));
    CHECK(lattice.costToGo()[lattice.start()] == Approx(56.0));

    // A thin wall across the road: edges whose ends are valid but whose sweep crosses it are
    // dropped, so no path reaches the goal.
    Scenario w = straightScenario();
    w.map.obstacles = {{{30.0, 29.0}, {30.05, 29.0}, {30.05, 31.0}, {30.0, 31.0}}};
    const ObstacleMap wall(w.map);
    const LatticeRoadmap blocked(w.robots[0], ReferencePath(w.robots[0].reference), 6.0, 0.5, wall, 0.1);
    CHECK(blocked.droppedEdges() > blocked.droppedVertices());
    for (const auto &e : boost::make_iterator_range(boost::edges(blocked.graph())))
    {
        const LatticeVertex &a = blocked.vertex(boost::source(e, blocked.graph()));
        const LatticeVertex &b = blocked.vertex(boost::target(e, blocked.graph()));
        CHECK_FALSE((a.pose.x < 30.0 && b.pose.x > 30.0));
    }
    CHECK(blocked.costToGo()[blocked.start()] == LatticeRoadmap::unreachable);
}

TEST_CASE("lattice: a base far too small for the path is refused before any vertex is made", "[lattice]")
{
    Scenario s = straightScenario();
    s.robots[0] = straightRobot("r1", {2.0, 30.0}, {32.0, 30.0}); // L = 30
    const ReferencePath path(s.robots[0].reference);
    const ObstacleMap map(s.map);
    // 30 / 1e-9 points would not fit in memory (and overflowed the int cast before).
    CHECK_THROWS_WITH(
        LatticeRoadmap(s.robots[0], path, 1e-9, 1.0, map, 0.1),
        Catch::Contains("lattice of robot r1: base 1e-09 on a reference of 30 m would make ") &&
            Catch::Contains("points, more than the bound of 1000000; use a larger base"));
    // At the bound: 1 + 30 / 3e-5 = 1000001 points (building one just under it takes seconds).
    CHECK_THROWS_WITH(LatticeRoadmap(s.robots[0], path, 3e-5, 1.0, map, 0.1),
                      Catch::Contains("would make 1000001 points, more than the bound of 1000000"));
}
