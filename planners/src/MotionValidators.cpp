#include "junction/planners/MotionValidators.h"

#include "junction/planners/StateSpaces.h"
#include "junction/planners/scenario/FootprintSweep.h"
#include "junction/planners/scenario/ObstacleMap.h"

#include <cmath>

namespace junction::planners
{
    namespace ob = ompl::base;

    namespace
    {
        /** Reports a failed check to OMPL: the last valid fraction and state. */
        void setLastValid(const ob::SpaceInformation *si, const ob::State *s1, const ob::State *s2, double t,
                          std::pair<ob::State *, double> &lastValid)
        {
            if (lastValid.first != nullptr)
                si->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
            lastValid.second = t;
        }
    } // namespace

    MapMotionValidator::MapMotionValidator(ob::SpaceInformation *si, std::shared_ptr<const ObstacleMap> map,
                                           Footprint footprint, double maxStep)
      : ob::MotionValidator(si)
      , map_(std::move(map))
      , footprint_(footprint)
      , maxStep_(maxStep)
    {
    }

    bool MapMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        const bool ok =
            motionValidOnMap(*map_, {poseOf(s1), poseOf(s2), footprint_.length, footprint_.width}, maxStep_);
        ok ? ++valid_ : ++invalid_;
        return ok;
    }

    bool MapMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                         std::pair<ob::State *, double> &lastValid) const
    {
        const std::vector<FootprintMotion> motion{{poseOf(s1), poseOf(s2), footprint_.length, footprint_.width}};
        const SweepSamples samples(motion, maxStep_);
        const unsigned k = samples.firstRejected([&](unsigned, const std::vector<OrientedBox> &boxes)
                                                 { return map_->isValid(boxes[0]); });
        if (k <= samples.steps())
        {
            setLastValid(si_, s1, s2, k == 0 ? 0.0 : samples.fraction(k - 1), lastValid);
            ++invalid_;
            return false;
        }
        ++valid_;
        return true;
    }

    CompositeMotionValidator::CompositeMotionValidator(ob::SpaceInformation *si, std::shared_ptr<const ObstacleMap> map,
                                                       std::vector<Footprint> robots, double maxStep)
      : ob::MotionValidator(si)
      , map_(std::move(map))
      , robots_(std::move(robots))
      , maxStep_(maxStep)
    {
    }

    double CompositeMotionValidator::firstFailure(const ob::State *s1, const ob::State *s2, double *lastGood) const
    {
        const std::size_t count = robots_.size();
        std::vector<FootprintMotion> motions;
        motions.reserve(count);
        for (std::size_t i = 0; i < count; ++i)
            motions.push_back({robotPose(s1, i), robotPose(s2, i), robots_[i].length, robots_[i].width});
        const SweepSamples samples(motions, maxStep_);
        std::vector<double> reach(count);
        for (std::size_t i = 0; i < count; ++i)
            reach[i] = samples.grownReach(i);
        // Broad phase over the whole motion: pairs whose bounding circles never meet.
        std::vector<std::pair<std::size_t, std::size_t>> pairs;
        for (std::size_t i = 0; i < count; ++i)
            for (std::size_t j = i + 1; j < count; ++j)
                if (closestCentreApproach(motions[i], motions[j]) <
                    halfDiagonal(motions[i].length, motions[i].width) +
                        halfDiagonal(motions[j].length, motions[j].width))
                    pairs.emplace_back(i, j);

        const unsigned k = samples.firstRejected(
            [&](unsigned, const std::vector<OrientedBox> &boxes)
            {
                for (const OrientedBox &box : boxes)
                    if (!map_->isValid(box))
                        return false;
                for (const auto &[i, j] : pairs)
                    if (std::hypot(boxes[i].pose.x - boxes[j].pose.x, boxes[i].pose.y - boxes[j].pose.y) <
                            reach[i] + reach[j] &&
                        overlaps(boxes[i], boxes[j]))
                        return false;
                return true;
            });
        if (k > samples.steps())
        {
            *lastGood = 1.0;
            return 2.0;
        }
        *lastGood = k == 0 ? 0.0 : samples.fraction(k - 1);
        return samples.fraction(k);
    }

    bool CompositeMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        double lastGood = 0.0;
        const bool ok = firstFailure(s1, s2, &lastGood) > 1.0;
        ok ? ++valid_ : ++invalid_;
        return ok;
    }

    bool CompositeMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                               std::pair<ob::State *, double> &lastValid) const
    {
        double lastGood = 0.0;
        if (firstFailure(s1, s2, &lastGood) > 1.0)
        {
            ++valid_;
            return true;
        }
        setLastValid(si_, s1, s2, lastGood, lastValid);
        ++invalid_;
        return false;
    }
} // namespace junction::planners
