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
    } // namespace

    unsigned sampleSteps(const std::vector<FootprintMotion> &motions, double maxStep)
    {
        double largest = 0.0;
        for (const FootprintMotion &m : motions)
            largest = std::max(largest, bound(m));
        return std::max(1u, static_cast<unsigned>(std::ceil(largest / maxStep)));
    }

    bool motionValidOnMap(const ObstacleMap &map, const FootprintMotion &motion, double maxStep)
    {
        const double d = bound(motion);
        if (d == 0.0)
            return map.isValid(grownBox(motion, 0.0, 0.0));
        const unsigned n = sampleSteps({motion}, maxStep);
        const double grow = 0.5 * d / n;
        for (unsigned k = 0; k <= n; ++k)
            if (!map.isValid(grownBox(motion, static_cast<double>(k) / n, grow)))
                return false;
        return true;
    }

    double closestCentreApproach(const FootprintMotion &a, const FootprintMotion &b)
    {
        // The centres' difference moves linearly in t: d(t) = d0 + t * v.
        const double d0x = a.from.x - b.from.x, d0y = a.from.y - b.from.y;
        const double vx = (a.to.x - a.from.x) - (b.to.x - b.from.x);
        const double vy = (a.to.y - a.from.y) - (b.to.y - b.from.y);
        const double vv = vx * vx + vy * vy;
        const double t = vv > 0.0 ? std::clamp(-(d0x * vx + d0y * vy) / vv, 0.0, 1.0) : 0.0;
        return std::hypot(d0x + t * vx, d0y + t * vy);
    }

    bool motionsMayCollide(const FootprintMotion &a, const FootprintMotion &b, double maxStep)
    {
        if (closestCentreApproach(a, b) >= halfDiagonal(a.length, a.width) + halfDiagonal(b.length, b.width))
            return false; // the bounding circles never meet
        const unsigned n = sampleSteps({a, b}, maxStep);
        const double growA = 0.5 * bound(a) / n;
        const double growB = 0.5 * bound(b) / n;
        const double reach = halfDiagonal(a.length + 2.0 * growA, a.width + 2.0 * growA) +
                             halfDiagonal(b.length + 2.0 * growB, b.width + 2.0 * growB);
        for (unsigned k = 0; k <= n; ++k)
        {
            const double t = static_cast<double>(k) / n;
            const OrientedBox boxA = grownBox(a, t, growA);
            const OrientedBox boxB = grownBox(b, t, growB);
            if (std::hypot(boxA.pose.x - boxB.pose.x, boxA.pose.y - boxB.pose.y) >= reach)
                continue; // bounding circles apart
            if (overlaps(boxA, boxB))
                return true;
        }
        return false;
    }
} // namespace junction::planners
