#include "junction/planners/scenario/Trajectory.h"

#include <catch2/catch.hpp>

using namespace junction::planners;

TEST_CASE("finalRunAtFullSpeed drives the moves after the last wait at full speed", "[trajectory]")
{
    // Speed 2. Moves of 3 and 1 timed as 2 and 1 (a 0.5 time step rounds 1.5 up to 2 and 0.5 up
    // to 1), a wait of 1, then moves of 4 (timed 2.5) and a turn in place (timed 1).
    RobotTrajectory t;
    t.maxSpeed = 2.0;
    t.waypoints = {{0.0, {0, 0, 0}}, {2.0, {3, 0, 0}}, {3.0, {4, 0, 0}},
                   {4.0, {4, 0, 0}}, {6.5, {8, 0, 0}}, {7.5, {8, 0, 1.0}}};
    const RobotTrajectory out = finalRunAtFullSpeed(t);
    REQUIRE(out.waypoints.size() == t.waypoints.size());
    // Before the wait and the wait itself: as they were.
    for (std::size_t k = 0; k <= 3; ++k)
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
