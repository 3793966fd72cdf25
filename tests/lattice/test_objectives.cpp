// Time-aware objectives (Objective.h), the composite step costs and heuristics of each objective
// (CompositeRoadmap) and the retimed execution of a plan (Retiming.h).

#include "PlanningFixtures.h"
#include "junction/framework/Rng.h"
#include "junction/planners/lattice/CompositeRoadmap.h"
#include "junction/planners/lattice/DefaultLattices.h"
#include "junction/planners/scenario/Objective.h"
#include "junction/planners/scenario/PlanningError.h"
#include "junction/planners/scenario/Retiming.h"
#include "junction/planners/scenario/Validator.h"

#include <catch2/catch.hpp>
#include <limits>
#include <map>
#include <queue>

using namespace junction::planners;
using namespace junction::test;

namespace
{
    /** Two robots 10 apart on an empty 20 x 20 map: a (speed 1) drives 2 -> 6 -> 10 along y = 2,
        b (speed 2) waits one step at x = 2, y = 12, then drives to x = 8. */
    Scenario waitScenario()
    {
        Scenario s;
        s.name = "test-wait";
        s.map.width = 20.0;
        s.map.height = 20.0;
        s.robots = {straightRobot("a", {2.0, 2.0}, {10.0, 2.0}), straightRobot("b", {2.0, 12.0}, {8.0, 12.0})};
        s.robots[1].maxSpeed = 2.0;
        return s;
    }

    CompositePoses waitPlan()
    {
        return {{{2.0, 2.0, 0.0}, {2.0, 12.0, 0.0}},
                {{6.0, 2.0, 0.0}, {2.0, 12.0, 0.0}},   // step 1: a drives 4, b waits
                {{10.0, 2.0, 0.0}, {8.0, 12.0, 0.0}}}; // step 2: a drives 4, b drives 6
    }
} // namespace

TEST_CASE("objectives: names, w and the refusals", "[objective]")
{
    CHECK(Objective::names() == std::vector<std::string>{"length", "makespan", "flowtime", "delay", "weighted"});
    for (const std::string &name : Objective::names())
        CHECK(Objective::parse(name).name() == name);
    CHECK_FALSE(Objective::parse("length").timed());
    CHECK(Objective::parse("delay").timed());
    CHECK(Objective::parse("weighted", 0.5).weight == 0.5);
    CHECK_THROWS_WITH(
        Objective::parse("fastest"),
        "objective: unknown objective 'fastest', expected one of length|makespan|flowtime|delay|weighted");
    CHECK_THROWS_WITH(Objective::parse("weighted", -1.0), "objective: w must be a finite number >= 0");
    CHECK_THROWS_AS(Objective::parse("weighted", std::numeric_limits<double>::infinity()), PlanningError);
}

TEST_CASE("objectives: worked numbers of a two-robot plan with a wait", "[objective]")
{
    const Scenario s = waitScenario();
    // Synchronized steps: T_1 = max(4/1, 0) = 4, T_2 = max(4/1, 6/2) = 4. Both arrive at 8.
    const std::vector<RobotTrajectory> sync = buildTrajectories(s.robots, waitPlan());
    const ValidationReport r = validateTrajectories(s, sync);
    REQUIRE(r.valid);
    CHECK(r.totalLength == Approx(14.0)); // 8 + 6
    CHECK(r.makespan == Approx(8.0));
    CHECK(r.flowtime == Approx(16.0)); // 8 + 8
    CHECK(r.delay == Approx(5.0));     // a: 8 - 8/1 = 0; b: 8 - 6/2 = 5
    CHECK(waitCount(sync[1]) == 1);
    // Free-flow times along the shortest lattice paths, here the robots' own: 8/1 + 6/2 = 11.
    const double freeFlow = 11.0;
    CHECK(Objective::parse("length").value(r, freeFlow) == Approx(14.0));
    CHECK(Objective::parse("makespan").value(r, freeFlow) == Approx(8.0));
    CHECK(Objective::parse("flowtime").value(r, freeFlow) == Approx(16.0));
    CHECK(Objective::parse("delay").value(r, freeFlow) == Approx(5.0));                   // 16 - 11
    CHECK(Objective::parse("weighted", 0.5).value(r, freeFlow) == Approx(22.0));          // 14 + 0.5 * 16
    CHECK(Objective::parse("weighted", 0.0).value(r, freeFlow) == Approx(r.totalLength)); // w = 0: length

    // Retimed: the robots are 10 apart, so nothing orders b after a; b drives at once, 6 / 2 = 3.
    const std::vector<RobotTrajectory> retimed = retimeTrajectories(s.robots, waitPlan());
    const ValidationReport q = validateTrajectories(s, retimed);
    REQUIRE(q.valid);
    CHECK(q.totalLength == Approx(14.0));
    CHECK(q.makespan == Approx(8.0));
    CHECK(retimed[0].arrival() == Approx(8.0));
    CHECK(retimed[1].arrival() == Approx(3.0));
    CHECK(q.flowtime == Approx(11.0));
    CHECK(q.delay == Approx(0.0).margin(1e-12));
    CHECK(waitCount(retimed[1]) == 0);
    CHECK(Objective::parse("delay").value(q, freeFlow) == Approx(0.0).margin(1e-12));
}

TEST_CASE("retiming keeps the plan's order where the robots' sweeps meet", "[objective][retiming]")
{
    // a drives east through the crossing point (30, 30) in steps 1-2; b waits, then drives north
    // through it in steps 3-4. Retimed, b may leave only when a has cleared its way.
    Scenario s;
    s.name = "test-crossing";
    s.map.width = 60.0;
    s.map.height = 60.0;
    s.robots = {straightRobot("a", {20.0, 30.0}, {40.0, 30.0}), straightRobot("b", {30.0, 20.0}, {30.0, 40.0})};
    const double up = std::numbers::pi / 2.0;
    const CompositePoses plan = {{{20.0, 30.0, 0.0}, {30.0, 20.0, up}},
                                 {{30.0, 30.0, 0.0}, {30.0, 20.0, up}},
                                 {{40.0, 30.0, 0.0}, {30.0, 20.0, up}},
                                 {{40.0, 30.0, 0.0}, {30.0, 30.0, up}},
                                 {{40.0, 30.0, 0.0}, {30.0, 40.0, up}}};
    const std::vector<RobotTrajectory> sync = buildTrajectories(s.robots, plan);
    REQUIRE(validateTrajectories(s, sync).valid);
    const std::vector<RobotTrajectory> retimed = retimeTrajectories(s.robots, plan);
    const ValidationReport r = validateTrajectories(s, retimed);
    CHECK(r.valid);
    for (std::size_t i = 0; i < 2; ++i)
        CHECK(retimed[i].arrival() <= sync[i].arrival() + 1e-9);
    // b starts driving only after a has left the crossing (a reaches x = 40 at t = 20).
    CHECK(retimed[1].waypoints[1].t == Approx(20.0));
    CHECK(retimed[1].arrival() == Approx(40.0));
    CHECK_THROWS_AS(retimeTrajectories(s.robots, {}), PlanningError);
    CHECK_THROWS_AS(retimeTrajectories(s.robots, plan, 0.0), PlanningError);
}

TEST_CASE("objectives: step costs, and H never exceeds the true remaining cost", "[objective][heuristic]")
{
    Scenario s = crossScenario(2);
    s.robots[1].maxSpeed = 1.5;
    const ObstacleMap map(s.map);
    const Lattices lattices = buildLattices(s, map, 4.0, 1.5, 0.1);
    CompositeRoadmap roadmap(lattices, s.robots, 0.1);
    const auto &g0 = roadmap.graph(0);
    const auto &g1 = roadmap.graph(1);
    const std::size_t n0 = g0.position.size(), n1 = g1.position.size();

    // A step: both robots take their first out-edge from the start.
    const std::uint32_t from[2] = {g0.start, g1.start};
    const std::uint32_t to[2] = {g0.out[g0.firstOut[from[0]]].target, g1.out[g1.firstOut[from[1]]].target};
    const double l0 = g0.out[g0.firstOut[from[0]]].length, l1 = g1.out[g1.firstOut[from[1]]].length;
    const double duration = std::max(l0 / 1.0, l1 / 1.5);
    std::vector<std::uint32_t> motions(2);
    roadmap.setObjective(Objective::parse("length"));
    CHECK(roadmap.stepCost(from, to, motions) == l0 + l1);
    roadmap.setObjective(Objective::parse("makespan"));
    CHECK(roadmap.stepCost(from, to, motions) == Approx(duration));
    roadmap.setObjective(Objective::parse("flowtime"));
    CHECK(roadmap.stepCost(from, to, motions) == Approx(2.0 * duration));
    roadmap.setObjective(Objective::parse("weighted", 2.0));
    CHECK(roadmap.stepCost(from, to, motions) == Approx(l0 + l1 + 2.0 * 2.0 * duration));
    // A robot at its goal has arrived: it no longer counts under flowtime.
    const std::uint32_t atGoal[2] = {g0.goal, g1.start};
    const std::uint32_t next[2] = {g0.goal, to[1]};
    roadmap.setObjective(Objective::parse("delay"));
    CHECK(roadmap.stepCost(atGoal, next, motions) == Approx(l1 / 1.5));

    // The cheapest remaining cost of every composite vertex to the goal over all composite steps,
    // conflicts ignored (so no conflict-free plan is cheaper): Dijkstra from the goal backwards.
    auto id = [&](std::uint32_t a, std::uint32_t b) { return static_cast<std::size_t>(a) * n1 + b; };
    for (const std::string &name : Objective::names())
    {
        roadmap.setObjective(Objective::parse(name, 0.7));
        std::vector<double> best(n0 * n1, std::numeric_limits<double>::infinity());
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        best[id(g0.goal, g1.goal)] = 0.0;
        open.push({0.0, id(g0.goal, g1.goal)});
        while (!open.empty())
        {
            const auto [c, v] = open.top();
            open.pop();
            if (c > best[v])
                continue;
            const std::uint32_t w[2] = {static_cast<std::uint32_t>(v / n1), static_cast<std::uint32_t>(v % n1)};
            // Predecessors: each robot comes from an in-neighbour or waited.
            std::vector<std::uint32_t> p0{w[0]}, p1{w[1]};
            for (std::uint32_t k = g0.firstIn[w[0]]; k < g0.firstIn[w[0] + 1]; ++k)
                p0.push_back(g0.in[k]);
            for (std::uint32_t k = g1.firstIn[w[1]]; k < g1.firstIn[w[1] + 1]; ++k)
                p1.push_back(g1.in[k]);
            for (std::uint32_t a : p0)
                for (std::uint32_t b : p1)
                {
                    const std::uint32_t u[2] = {a, b};
                    if (!roadmap.adjacent(u, w))
                        continue;
                    const double step = roadmap.stepCost(u, w, motions);
                    REQUIRE(step >= 0.0);
                    if (c + step < best[id(a, b)])
                    {
                        best[id(a, b)] = c + step;
                        open.push({c + step, id(a, b)});
                    }
                }
        }
        junction::Rng rng(7);
        std::size_t checked = 0;
        for (int trial = 0; trial < 2000; ++trial)
        {
            const std::uint32_t v[2] = {static_cast<std::uint32_t>(rng.index(n0)),
                                        static_cast<std::uint32_t>(rng.index(n1))};
            if (!(best[id(v[0], v[1])] < std::numeric_limits<double>::infinity()))
                continue;
            ++checked;
            INFO(name << " at (" << v[0] << ", " << v[1] << ")");
            CHECK(roadmap.costToGo(v) <= best[id(v[0], v[1])] + 1e-9);
        }
        CHECK(checked > 500);
        // At the start the bound is what each robot alone needs.
        const std::uint32_t start[2] = {g0.start, g1.start};
        const double t0 = g0.costToGo[g0.start] / 1.0, t1 = g1.costToGo[g1.start] / 1.5;
        const std::map<std::string, double> expected{
            {"length", g0.costToGo[g0.start] + g1.costToGo[g1.start]},
            {"makespan", std::max(t0, t1)},
            {"flowtime", t0 + t1},
            {"delay", t0 + t1},
            {"weighted", g0.costToGo[g0.start] + g1.costToGo[g1.start] + 0.7 * (t0 + t1)}};
        CHECK(roadmap.costToGo(start) == Approx(expected.at(name)));
    }
}
