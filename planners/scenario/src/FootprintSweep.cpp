#include "junction/planners/scenario/FootprintSweep.h"

#include "junction/planners/scenario/ObstacleMap.h"

#include <algorithm>
#include <cmath>

namespace junction::planners
{
    Pose poseOnMotion(const Pose &from, const Pose &to, double t)
    {
        return {from.x + t * (to.x - from.x), from.y + t * (to.y - from.y),
                normalizeAngle(from.theta + t * angleDifference(from.theta, to.theta))};
    }

    double halfDiagonal(double length, double width)
    {
        return 0.5 * std::hypot(length, width);
    }

    double displacementBound(const Pose &from, const Pose &to, double reach)
    {
        return std::hypot(to.x - from.x, to.y - from.y) + std::abs(angleDifference(from.theta, to.theta)) * reach;
    }

    namespace
    {
        double bound(const FootprintMotion &m)
        {
            return displacementBound(m.from, m.to, halfDiagonal(m.length, m.width));
        }

        /** The footprint at fraction t, grown by `grow` on every side. */
        OrientedBox grownBox(const FootprintMotion &m, double t, double grow)
        {
            return {poseOnMotion(m.from, m.to, t), m.length + 2.0 * grow, m.width + 2.0 * grow};
        }

        /** The centres' difference at the t in [0, 1] where they are closest; it moves linearly in t:
            d(t) = d0 + t * v. */
        Vec2 closestCentreOffset(const FootprintMotion &a, const FootprintMotion &b)
        {
            const double d0x = a.from.x - b.from.x, d0y = a.from.y - b.from.y;
            const double vx = (a.to.x - a.from.x) - (b.to.x - b.from.x);
            const double vy = (a.to.y - a.from.y) - (b.to.y - b.from.y);
            const double vv = vx * vx + vy * vy;
            const double t = vv > 0.0 ? std::clamp(-(d0x * vx + d0y * vy) / vv, 0.0, 1.0) : 0.0;
            return {d0x + t * vx, d0y + t * vy};
        }
    } // namespace

    unsigned sampleSteps(const std::vector<FootprintMotion> &motions, double maxStep)
    {
        double largest = 0.0;
        for (const FootprintMotion &m : motions)
            largest = std::max(largest, bound(m));
        // Clamped before the cast (a cast of an out-of-range double is undefined).
        const double steps = std::min(std::ceil(largest / maxStep), 4e9);
        return steps >= 1.0 ? static_cast<unsigned>(steps) : 1u;
    }

    SweepSamples::SweepSamples(const std::vector<FootprintMotion> &motions, double maxStep)
      : motions_(motions)
      , steps_(sampleSteps(motions, maxStep))
    {
        inflation_.reserve(motions.size());
        for (const FootprintMotion &m : motions)
            inflation_.push_back(0.5 * bound(m) / steps_);
    }

    double SweepSamples::grownReach(std::size_t i) const
    {
        const FootprintMotion &m = motions_[i];
        return halfDiagonal(m.length + 2.0 * inflation_[i], m.width + 2.0 * inflation_[i]);
    }

    OrientedBox SweepSamples::footprint(std::size_t i, unsigned k) const
    {
        return grownBox(motions_[i], fraction(k), inflation_[i]);
    }

    bool motionValidOnMap(const ObstacleMap &map, const FootprintMotion &motion, double maxStep)
    {
        if (bound(motion) == 0.0)
            return map.isValid(grownBox(motion, 0.0, 0.0)); // every sample is this one
        const std::vector<FootprintMotion> motions{motion};
        const SweepSamples samples(motions, maxStep);
        return samples.firstRejected([&](unsigned, const std::vector<OrientedBox> &boxes)
                                     { return map.isValid(boxes[0]); }) > samples.steps();
    }

    double closestCentreApproach(const FootprintMotion &a, const FootprintMotion &b)
    {
        const Vec2 e = closestCentreOffset(a, b);
        return std::hypot(e.x, e.y);
    }

    bool centresStayApart(const FootprintMotion &a, const FootprintMotion &b, double r)
    {
        const Vec2 e = closestCentreOffset(a, b);
        return e.x * e.x + e.y * e.y >= r * r;
    }

    bool motionsMayCollide(const FootprintMotion &a, const FootprintMotion &b, double maxStep)
    {
        if (closestCentreApproach(a, b) >= halfDiagonal(a.length, a.width) + halfDiagonal(b.length, b.width))
            return false; // the bounding circles never meet
        const std::vector<FootprintMotion> motions{a, b};
        const SweepSamples samples(motions, maxStep);
        const double reach = samples.grownReach(0) + samples.grownReach(1);
        return samples.firstRejected(
                   [&](unsigned, const std::vector<OrientedBox> &boxes)
                   {
                       const OrientedBox &boxA = boxes[0], &boxB = boxes[1];
                       if (std::hypot(boxA.pose.x - boxB.pose.x, boxA.pose.y - boxB.pose.y) >= reach)
                           return true; // bounding circles apart
                       return !overlaps(boxA, boxB);
                   }) <= samples.steps();
    }
} // namespace junction::planners
