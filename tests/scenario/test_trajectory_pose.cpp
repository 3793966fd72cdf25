// RobotTrajectory::poseAt(t, next), the form with the waypoint search done by the caller, against
// poseAt(t) at the ends, at every waypoint and between them (prioritized planning walks its
// reservations with it).

#include "junction/planners/scenario/Trajectory.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

using namespace junction::planners;

TEST_CASE("trajectory: poseAt with the caller's upper bound gives poseAt's very pose", "[trajectory]")
{
    RobotTrajectory t;
    t.id = "r";
    t.waypoints = {{0.5, {0.0, 0.0, 0.1}},
                   {1.0, {1.0, 0.0, 0.1}},
                   {1.75, {1.0, 2.0, 3.1}},
                   {2.0, {1.0, 2.0, -3.1}},
                   {3.0, {4.0, 2.0, -3.1}}};
    std::vector<double> times{-1.0, 0.0, 3.0, 3.5};
    for (const Waypoint &w : t.waypoints)
        times.push_back(w.t);
    for (std::size_t k = 0; k + 1 < t.waypoints.size(); ++k)
        for (const double s : {0.1, 0.5, 0.9})
            times.push_back(t.waypoints[k].t + s * (t.waypoints[k + 1].t - t.waypoints[k].t));
    for (const double time : times)
    {
        const auto next = std::upper_bound(t.waypoints.begin(), t.waypoints.end(), time,
                                           [](double v, const Waypoint &w) { return v < w.t; });
        const Pose a = t.poseAt(time), b = t.poseAt(time, next);
        CAPTURE(time);
        CHECK(a.x == b.x);
        CHECK(a.y == b.y);
        CHECK(a.theta == b.theta);
    }
    // Worked numbers: linear between waypoints, the heading along the shorter arc.
    CHECK(t.poseAt(0.75).x == Approx(0.5));
    CHECK(t.poseAt(1.375).y == Approx(1.0));
    CHECK(std::abs(t.poseAt(1.875).theta) == Approx(3.1 + 0.5 * (2.0 * 3.14159265358979 - 6.2)).epsilon(1e-9));
    CHECK(t.poseAt(2.5).x == Approx(2.5));
    CHECK(t.poseAt(1.0).x == 1.0);      // at a waypoint, the waypoint
    CHECK(t.poseAt(-1.0).theta == 0.1); // before the first, the first
    CHECK(t.poseAt(3.5).x == 4.0);      // after the last, the last
}
