// Final runs at full speed (FinalRuns.h): what prioritized planning's time step rounding costs, given back
// where the validator accepts it.
#include "junction/planners/scenario/FinalRuns.h"

#include <catch2/catch.hpp>
#include <numbers>

using namespace junction::planners;

TEST_CASE("finalRunAtFullSpeed drives the moves after the last wait at full speed", "[final-runs]")
{
    // Speed 2. Moves of 3 and 1 timed as 2 and 1 (a 0.5 time step rounds 1.5 up to 2 and 0.5 up
    // to 1), a wait of 1, then a move of 4 (timed 2.5) and a turn in place (timed 1).
    RobotTrajectory t;
    t.maxSpeed = 2.0;
    t.waypoints = {{0.0, {0, 0, 0}}, {2.0, {3, 0, 0}}, {3.0, {4, 0, 0}},
                   {4.0, {4, 0, 0}}, {6.5, {8, 0, 0}}, {7.5, {8, 0, 1.0}}};
    const RobotTrajectory out = finalRunAtFullSpeed(t);
    REQUIRE(out.waypoints.size() == t.waypoints.size());
    for (std::size_t k = 0; k <= 3; ++k) // before the wait and the wait itself: as they were
        CHECK(out.waypoints[k].t == t.waypoints[k].t);
    CHECK(out.waypoints[4].t == Approx(4.0 + 4.0 / 2.0)); // 6, not 6.5
    CHECK(out.waypoints[5].t == Approx(6.0 + 1.0));       // the turn keeps its 1
    for (std::size_t k = 0; k < t.waypoints.size(); ++k)
        CHECK(out.waypoints[k].pose.x == t.waypoints[k].pose.x);

    // No wait at all: the whole path (3 + 1 + 4 at speed 2 = 4).
    RobotTrajectory nonstop = t;
    nonstop.waypoints = {{0.0, {0, 0, 0}}, {2.0, {3, 0, 0}}, {3.0, {4, 0, 0}}, {5.5, {8, 0, 0}}};
    CHECK(finalRunAtFullSpeed(nonstop).arrival() == Approx(4.0));
    // A move already at full speed is never slowed down.
    RobotTrajectory fast = nonstop;
    fast.waypoints = {{0.0, {0, 0, 0}}, {1.0, {3, 0, 0}}};
    CHECK(finalRunAtFullSpeed(fast).arrival() == 1.0);
}

namespace
{
    RobotSpec robot(const std::string &id, Pose start, Pose goal)
    {
        RobotSpec r;
        r.id = id;
        r.start = start;
        r.goal = goal;
        r.reference = {{start.x, start.y}, {goal.x, goal.y}};
        return r;
    }
    RobotTrajectory straight(const RobotSpec &r, double duration)
    {
        return {r.id, r.length, r.width, r.maxSpeed, {{0.0, r.start}, {duration, r.goal}}};
    }
} // namespace

TEST_CASE("tightenFinalRuns keeps only the speed-ups the validator accepts and the objective rewards", "[final-runs]")
{
    // An empty 60 x 60 map, speed 1, 56 long routes. `cross` drives north along x = 30 at full speed
    // (56 s) and is at y = 30 at t = 28. `slow` drives east along y = 30 at 0.8 (70 s): its centre is
    // within 2 of x = 30 over t in [32.5, 37.5], after `cross` left; at full speed that would be
    // [26, 30], when `cross` is there. `free` drives east along y = 50 at 0.8, far from both.
    Scenario s;
    s.name = "final-runs";
    s.map.width = 60.0;
    s.map.height = 60.0;
    const double north = std::numbers::pi / 2.0;
    s.robots = {robot("cross", {30, 2, north}, {30, 58, north}), robot("slow", {2, 30, 0}, {58, 30, 0}),
                robot("free", {2, 50, 0}, {58, 50, 0})};
    const std::vector<RobotTrajectory> planned = {straight(s.robots[0], 56.0), straight(s.robots[1], 70.0),
                                                  straight(s.robots[2], 70.0)};
    const ValidationReport before = validateTrajectories(s, planned);
    REQUIRE(before.valid);
    CHECK(before.flowtime == Approx(56.0 + 70.0 + 70.0));
    {
        std::vector<RobotTrajectory> all = planned;
        all[1] = finalRunAtFullSpeed(all[1]);
        CHECK_FALSE(validateTrajectories(s, all).valid); // slow at full speed meets cross
    }

    SECTION("flowtime: all at once is refused, then free alone gains 14")
    {
        std::vector<RobotTrajectory> t = planned;
        ValidationReport report = before;
        CHECK(tightenFinalRuns(s, Objective{ObjectiveKind::Flowtime}, 0.0, t, report) == 1);
        CHECK(report.valid);
        CHECK(report.flowtime == Approx(56.0 + 70.0 + 56.0));
        CHECK(t[0].arrival() == 56.0);
        CHECK(t[1].arrival() == 70.0);
        CHECK(t[2].arrival() == Approx(56.0));
        CHECK(report.totalLength == Approx(before.totalLength)); // same paths
    }
    SECTION("makespan: free alone does not lower the latest arrival, so nothing changes")
    {
        std::vector<RobotTrajectory> t = planned;
        ValidationReport report = before;
        CHECK(tightenFinalRuns(s, Objective{ObjectiveKind::Makespan}, 0.0, t, report) == 0);
        CHECK(report.makespan == 70.0);
        CHECK(t[2].arrival() == 70.0);
    }
    SECTION("a plan at full speed already is left as it is")
    {
        std::vector<RobotTrajectory> t = {straight(s.robots[0], 56.0)};
        Scenario one = s;
        one.robots.resize(1);
        ValidationReport report = validateTrajectories(one, t);
        CHECK(tightenFinalRuns(one, Objective{ObjectiveKind::Flowtime}, 0.0, t, report) == 0);
        CHECK(t[0].arrival() == 56.0);
    }
}
