#pragma once
// OMPL motion validators with the collision semantics of docs/planning.md, conservative by the bound of
// FootprintSweep.h: no contact between samples is missed; motions whose clearance stays below maxStep
// may be rejected.

#include "junction/planners/ValidityCheckers.h"

#include <memory>
#include <ompl/base/MotionValidator.h>
#include <vector>

namespace junction::planners
{
    class ObstacleMap;

    /** One robot in SE(2) against the map: position on the segment, heading along the shorter arc. */
    class MapMotionValidator : public ompl::base::MotionValidator
    {
    public:
        MapMotionValidator(ompl::base::SpaceInformation *si, std::shared_ptr<const ObstacleMap> map,
                           Footprint footprint, double maxStep);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

    private:
        std::shared_ptr<const ObstacleMap> map_;
        Footprint footprint_;
        double maxStep_;
    };

    /** The synchronized composite motion: every robot moves from its pose in s1 to its pose in s2 at
        the same fraction t (as CompoundStateSpace::interpolate does), checked against the map and
        pairwise. A robot whose pose does not change (waiting, or parked at its goal) is an obstacle. */
    class CompositeMotionValidator : public ompl::base::MotionValidator
    {
    public:
        CompositeMotionValidator(ompl::base::SpaceInformation *si, std::shared_ptr<const ObstacleMap> map,
                                 std::vector<Footprint> robots, double maxStep);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        /** lastValid.second is the largest sample fraction up to which every sample passed. */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

    private:
        /** Fraction of the first failing sample (lastGood: the sample before it), or a value > 1 when
            every sample passes. */
        double firstFailure(const ompl::base::State *s1, const ompl::base::State *s2, double *lastGood) const;

        std::shared_ptr<const ObstacleMap> map_;
        std::vector<Footprint> robots_;
        double maxStep_;
    };
} // namespace junction::planners
