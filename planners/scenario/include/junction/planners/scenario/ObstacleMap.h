#pragma once
// Robot footprint versus map: inside the map rectangle and overlapping no obstacle. The exact
// separating-axis tests of Geometry.h run only on the obstacles whose bounding boxes an R-tree
// reports near the footprint, so maps with hundreds of obstacles stay cheap. No OMPL needed.

#include "junction/planners/scenario/Geometry.h"
#include "junction/planners/scenario/Scenario.h"

#include <memory>

namespace junction::planners
{
    class ObstacleMap
    {
    public:
        explicit ObstacleMap(const MapSpec &map);
        ~ObstacleMap();
        ObstacleMap(const ObstacleMap &) = delete;
        ObstacleMap &operator=(const ObstacleMap &) = delete;

        const MapSpec &map() const
        {
            return map_;
        }

        /** True when the footprint lies inside [0, W] x [0, H] and overlaps no obstacle's interior. */
        bool isValid(const OrientedBox &box) const;

        /** True when the footprint lies inside the map rectangle (boundary contact allowed). */
        bool insideMap(const OrientedBox &box) const;

        /** Index of an obstacle the footprint overlaps, or -1. */
        int overlappingObstacle(const OrientedBox &box) const;

        /** Distance from the footprint to the nearest obstacle or map border; 0 when not valid. */
        double clearance(const OrientedBox &box) const;

    private:
        int overlappingObstacle(const BoxCorners &corners) const;
        bool overlapsObstacle(const BoxCorners &corners) const;

        struct Index;
        MapSpec map_;
        std::unique_ptr<Index> index_;
    };
} // namespace junction::planners
