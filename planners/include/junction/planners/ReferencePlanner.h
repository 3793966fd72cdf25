#pragma once
// Reference paths for robots whose scenario gives none: a short feasible path for the robot's
// footprint against the map alone, planned with OMPL and made deterministic without OMPL's global
// seed (see docs/scenarios.md, "Computed references").

#include "junction/planners/scenario/Scenario.h"

#include <cstdint>
#include <vector>

namespace junction::planners
{
    class ObstacleMap;

    struct ReferencePlannerSettings
    {
        /** Largest radius of the arcs that round the corners of the shortcut path. */
        double cornerRadius = 6.0;
        /** Planner iterations; termination counts iterations, never time, so results do not
            depend on machine speed. */
        unsigned iterations = 20000;
        /** Clearance added around the footprint while planning; retried with 0 on failure. */
        double margin = 0.3;
        /** Spacing of the output polyline's points along the path. */
        double spacing = 0.5;
        /** Independently seeded planning attempts; the shortest result is kept. */
        unsigned attempts = 8;
        /** Footprint samples (map checks) one robot's planning may make over all its attempts: a
            deterministic bound on its time, whatever the map's size. */
        std::uint64_t maxSweepSamples = 250000000;
        /** Most points of one reference. */
        std::size_t maxPoints = 1000000;
        /** Master seed; each robot's planner stream is deriveSeed(seed, {scenario name, robot id}). */
        std::uint64_t seed = 1;
    };

    /** Settings from the scenario's planner section: reference_corner_radius,
        reference_iterations, reference_margin, reference_spacing, reference_seed, reference_attempts (all
        optional). */
    ReferencePlannerSettings referencePlannerSettings(const Scenario &scenario);

    /** Plans a polyline from robot.start to robot.goal whose footprint, heading along each segment and
        turning on the spot at its vertices (and from the start heading, to the goal heading), stays
        clear of the map: RRT-Connect in the plane with that swept-footprint motion check, a greedy
        deterministic shortcut, then corners rounded by arcs sampled every `spacing`; the shortest of
        `attempts` seeded runs. Every sweep is
        checked conservatively (FootprintSweep.h). On a map more than 16 times the area of the region
        around start and goal, that region is tried first. Returns the polyline start -> goal, or an
        empty vector (with *why set) when none was found within the iteration budget, the work bound
        maxSweepSamples or maxPoints. Same inputs, same output. */
    std::vector<Vec2> planReference(const ObstacleMap &map, const RobotSpec &robot, std::uint64_t seed,
                                    const ReferencePlannerSettings &settings, std::string *why = nullptr);

    /** The loader's source of missing references (Scenario.h): planReference with the scenario's
        settings, robot i's stream deriveSeed(reference_seed, {hash(scenario name), hash(robot id)}). */
    ReferenceSource referencePlanner();
} // namespace junction::planners
