// Validation time is bounded by the size of the problem, never by the values in it (issue 15, repro 1).
#include "junction/planners/scenario/Validator.h"

#include <catch2/catch.hpp>
#include <chrono>

using namespace junction::planners;

namespace
{
    /** A 60 m map with a wall along its bottom (y < 20) and one robot sliding along the wall, `gap` from
        it, between x = 10 and x = 40 over 30 s that start at `t0`. */
    std::pair<Scenario, std::vector<RobotTrajectory>> grazing(double t0, double gap)
    {
        Scenario s;
        s.name = "grazing";
        s.map.width = 60.0;
        s.map.height = 60.0;
        s.map.obstacles.push_back({{0.0, 0.0}, {60.0, 0.0}, {60.0, 20.0}, {0.0, 20.0}});
        RobotSpec r;
        r.id = "r1";
        const double y = 20.0 + 0.5 * r.width + gap;
        r.start = {10.0, y, 0.0};
        r.goal = {40.0, y, 0.0};
        r.reference = {{10.0, y}, {40.0, y}};
        s.robots.push_back(r);
        RobotTrajectory tr{r.id, r.length, r.width, r.maxSpeed, {{0.0, r.start}, {t0, r.start}, {t0 + 30.0, r.goal}}};
        return {s, {tr}};
    }

    double secondsOf(const std::function<void()> &f)
    {
        const auto start = std::chrono::steady_clock::now();
        f();
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
} // namespace

TEST_CASE("validator: a motion late in time still advances (time 2^56, where t + step == t)")
{
    const auto [scenario, trajectories] = grazing(72057594037927936.0, 1e-3);
    ValidationReport report;
    const double seconds = secondsOf([&, &s = scenario, &t = trajectories] { report = validateTrajectories(s, t); });
    CHECK(report.valid);
    CHECK(report.minMapClearance == Approx(1e-3).margin(1e-6));
    CHECK(seconds < 5.0);
}

TEST_CASE("validator: a motion grazing an obstacle for long is refused as uncertifiable, in bounded time")
{
    for (double t0 : {100.0, 72057594037927936.0})
    {
        const auto [scenario, trajectories] = grazing(t0, 1e-9);
        ValidationReport report;
        const double seconds =
            secondsOf([&, &s = scenario, &t = trajectories] { report = validateTrajectories(s, t); });
        CHECK_FALSE(report.valid);
        CHECK_THAT(report.reason,
                   Catch::Contains("robot r1 grazes obstacle 0") && Catch::Contains("cannot be certified"));
        CHECK(report.samples <= ValidationSettings{}.maxStepsPerCheck * 2);
        CHECK(seconds < 10.0);
    }
}

TEST_CASE("validator: the same motion with a clear gap is valid with few samples")
{
    const auto [scenario, trajectories] = grazing(100.0, 0.05);
    const ValidationReport report = validateTrajectories(scenario, trajectories);
    CHECK(report.valid);
    CHECK(report.samples < 10000);
}
