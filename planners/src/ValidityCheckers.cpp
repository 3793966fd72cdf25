#include "junction/planners/ValidityCheckers.h"

#include "junction/planners/StateSpaces.h"
#include "junction/planners/scenario/FootprintSweep.h"
#include "junction/planners/scenario/ObstacleMap.h"

#include <algorithm>
#include <cmath>

namespace junction::planners
{
    std::vector<Footprint> footprints(const Scenario &scenario)
    {
        std::vector<Footprint> result;
        for (const RobotSpec &r : scenario.robots)
            result.push_back({r.length, r.width});
        return result;
    }

    MapValidityChecker::MapValidityChecker(ompl::base::SpaceInformation *si, std::shared_ptr<const ObstacleMap> map,
                                           Footprint footprint)
      : ompl::base::StateValidityChecker(si)
      , map_(std::move(map))
      , footprint_(footprint)
    {
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    bool MapValidityChecker::isValid(const ompl::base::State *state) const
    {
        return map_->isValid({poseOf(state), footprint_.length, footprint_.width});
    }

    double MapValidityChecker::clearance(const ompl::base::State *state) const
    {
        return map_->clearance({poseOf(state), footprint_.length, footprint_.width});
    }

    CompositeValidityChecker::CompositeValidityChecker(ompl::base::SpaceInformation *si,
                                                       std::shared_ptr<const ObstacleMap> map,
                                                       std::vector<Footprint> robots)
      : ompl::base::StateValidityChecker(si)
      , map_(std::move(map))
      , robots_(std::move(robots))
    {
        for (const Footprint &f : robots_)
            reach_.push_back(halfDiagonal(f.length, f.width));
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    bool CompositeValidityChecker::isValid(const ompl::base::State *state) const
    {
        const std::vector<Pose> poses = robotPoses(state, robots_.size());
        for (std::size_t i = 0; i < poses.size(); ++i)
            if (!map_->isValid({poses[i], robots_[i].length, robots_[i].width}))
                return false;
        for (std::size_t i = 0; i < poses.size(); ++i)
            for (std::size_t j = i + 1; j < poses.size(); ++j)
            {
                if (std::hypot(poses[i].x - poses[j].x, poses[i].y - poses[j].y) >= reach_[i] + reach_[j])
                    continue; // bounding circles apart
                if (overlaps(OrientedBox{poses[i], robots_[i].length, robots_[i].width},
                             OrientedBox{poses[j], robots_[j].length, robots_[j].width}))
                    return false;
            }
        return true;
    }

    double CompositeValidityChecker::clearance(const ompl::base::State *state) const
    {
        if (!isValid(state))
            return 0.0;
        const std::vector<Pose> poses = robotPoses(state, robots_.size());
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < poses.size(); ++i)
        {
            const OrientedBox a{poses[i], robots_[i].length, robots_[i].width};
            best = std::min(best, map_->clearance(a));
            for (std::size_t j = i + 1; j < poses.size(); ++j)
                best = std::min(best, distance(a, OrientedBox{poses[j], robots_[j].length, robots_[j].width}));
        }
        return best;
    }
} // namespace junction::planners
