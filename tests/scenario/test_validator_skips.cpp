// The validator's skipped probes (ValidationSettings::skipBoundedProbes) change no report: on random
// plans, with and without them, the same verdict, reason and clearances, with fewer probes.
#include "junction/planners/scenario/Validator.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

using namespace junction::planners;

namespace
{
    /** A 60 m map with a box and a triangle, and `robots` robots whose random trajectories start at
        their starts and end at their goals. Lanes: nearly parallel robots 1.1 to 1.5 m apart along
        x (beside the box), driving and waiting at random speeds, some followed in their lane by a
        robot that copies their moves; most of these plans are valid. Otherwise random walks near the centre, which
       often collide. */
    std::pair<Scenario, std::vector<RobotTrajectory>> randomPlan(std::mt19937 &rng, bool lanes, std::size_t robots)
    {
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        Scenario s;
        s.name = lanes ? "lanes" : "walks";
        s.map.width = 60.0;
        s.map.height = 60.0;
        s.map.obstacles.push_back({{10.0, 20.0}, {50.0, 20.0}, {50.0, 28.9}, {10.0, 28.9}});
        s.map.obstacles.push_back({{40.0, 40.0}, {46.0, 40.0}, {43.0, 45.0}});
        std::vector<RobotTrajectory> out;
        double laneY = 29.9;
        for (std::size_t r = 0; r < robots; ++r)
        {
            RobotSpec spec;
            spec.id = "r" + std::to_string(r + 1);
            spec.length = 3.2;
            spec.width = 0.8;
            spec.maxSpeed = 1.0 + unit(rng);
            const bool queued = lanes && r % 3 == 2; // behind the robot before it, in its lane
            if (lanes && !queued && r > 0)
                laneY += 1.1 + 0.4 * unit(rng);
            Pose pose = lanes ? Pose{queued ? out.back().waypoints.front().pose.x - 3.6 - 2.0 * unit(rng)
                                            : 8.0 + 4.0 * unit(rng),
                                     laneY, 0.02 * (unit(rng) - 0.5)}
                              : Pose{25.0 + 10.0 * unit(rng), 30.5 + 8.0 * unit(rng), 6.3 * unit(rng)};
            RobotTrajectory tr{spec.id, spec.length, spec.width, spec.maxSpeed, {{0.0, pose}}};
            if (queued)
            {
                // The leader's drives and waits, a gap behind: only bounds carried along part them.
                spec.maxSpeed = tr.maxSpeed = out.back().maxSpeed;
                const double behind = out.back().waypoints.front().pose.x - pose.x;
                tr.waypoints = out.back().waypoints;
                for (Waypoint &w : tr.waypoints)
                    w.pose.x -= behind;
            }
            double t = 0.0;
            for (int k = 0; k < (queued ? 0 : 25); ++k)
            {
                t += 0.1 + 1.5 * unit(rng);
                const double dt = t - tr.waypoints.back().t;
                if (unit(rng) < 0.25)
                {
                    tr.waypoints.push_back({t, pose}); // a wait
                    continue;
                }
                const double step = spec.maxSpeed * dt * (0.3 + 0.7 * unit(rng));
                if (lanes)
                    pose = {std::min(pose.x + step, 55.0), pose.y, 0.02 * (unit(rng) - 0.5)};
                else
                {
                    const double heading = pose.theta + 0.8 * (unit(rng) - 0.5);
                    pose = {std::clamp(pose.x + step * std::cos(heading), 5.0, 55.0),
                            std::clamp(pose.y + step * std::sin(heading), 31.0, 55.0), heading};
                }
                tr.waypoints.push_back({t, pose});
            }
            spec.start = tr.waypoints.front().pose;
            spec.goal = tr.waypoints.back().pose;
            spec.reference = {{spec.start.x, spec.start.y}, {spec.goal.x, spec.goal.y}};
            s.robots.push_back(spec);
            out.push_back(std::move(tr));
        }
        return {s, out};
    }
} // namespace

TEST_CASE("validator: skipping the probes that bounds show harmless changes no report")
{
    std::mt19937 rng(7);
    ValidationSettings all;
    all.skipBoundedProbes = false;
    std::size_t valid = 0, invalid = 0, samplesSkipping = 0, samplesAll = 0;
    for (int run = 0; run < 400; ++run)
    {
        const bool lanes = run % 2 == 0;
        const auto [scenario, trajectories] = randomPlan(rng, lanes, lanes ? 8 : 5);
        const ValidationReport skipping = validateTrajectories(scenario, trajectories);
        const ValidationReport probed = validateTrajectories(scenario, trajectories, all);
        INFO("run " << run << ": " << probed.reason);
        REQUIRE(skipping.valid == probed.valid);
        CHECK(skipping.reason == probed.reason);
        // Bit for bit: the skipped probes are ones that could not have changed the smallest gaps.
        CHECK(skipping.minClearance == probed.minClearance);
        CHECK(skipping.minMapClearance == probed.minMapClearance);
        CHECK(skipping.samples <= probed.samples);
        (probed.valid ? valid : invalid) += 1;
        samplesSkipping += skipping.samples;
        samplesAll += probed.samples;
    }
    // Both verdicts occur, and the skips happen.
    CHECK(valid >= 100);
    CHECK(invalid >= 100);
    CHECK(samplesSkipping < samplesAll);
    WARN("valid " << valid << ", invalid " << invalid << "; probes " << samplesSkipping << " skipping, " << samplesAll
                  << " all");
}
