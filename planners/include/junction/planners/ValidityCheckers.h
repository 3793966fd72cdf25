#pragma once
// OMPL state validity checkers: one robot against the map, and all robots of a composite state
// against the map and each other. Exact (separating-axis tests); const methods are thread-safe.

#include "junction/planners/scenario/Scenario.h"

#include <memory>
#include <ompl/base/StateValidityChecker.h>
#include <vector>

namespace junction::planners
{
    class ObstacleMap;

    /** Footprint size of a robot. */
    struct Footprint
    {
        double length = 3.2;
        double width = 0.8;
    };

    std::vector<Footprint> footprints(const Scenario &scenario);

    /** An SE(2) state is valid when the robot's footprint is inside the map and off every obstacle. */
    class MapValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        MapValidityChecker(ompl::base::SpaceInformation *si, std::shared_ptr<const ObstacleMap> map,
                           Footprint footprint);

        bool isValid(const ompl::base::State *state) const override;
        /** Distance to the nearest obstacle or map border; 0 when invalid. */
        double clearance(const ompl::base::State *state) const override;

    private:
        std::shared_ptr<const ObstacleMap> map_;
        Footprint footprint_;
    };

    /** A composite state is valid when every robot is valid on the map and no two footprints
        overlap (bounding circles first, then the exact separating-axis test). */
    class CompositeValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        CompositeValidityChecker(ompl::base::SpaceInformation *si, std::shared_ptr<const ObstacleMap> map,
                                 std::vector<Footprint> robots);

        bool isValid(const ompl::base::State *state) const override;
        /** Smallest of the robots' map clearances and pairwise footprint distances; 0 when invalid. */
        double clearance(const ompl::base::State *state) const override;

        const std::vector<Footprint> &robots() const
        {
            return robots_;
        }

    private:
        std::shared_ptr<const ObstacleMap> map_;
        std::vector<Footprint> robots_;
        std::vector<double> reach_; // half diagonals
    };
} // namespace junction::planners
