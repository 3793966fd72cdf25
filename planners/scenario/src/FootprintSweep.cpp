#include "junction/planners/scenario/FootprintSweep.h"

#include "junction/planners/scenario/ObstacleMap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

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

    namespace
    {
        /** displacementBound given the motion's turn, angleDifference(from.theta, to.theta). */
        double displacementBound(const Pose &from, const Pose &to, double reach, double turn)
        {
            return std::hypot(to.x - from.x, to.y - from.y) + std::abs(turn) * reach;
        }
    } // namespace

    double displacementBound(const Pose &from, const Pose &to, double reach)
    {
        return displacementBound(from, to, reach, angleDifference(from.theta, to.theta));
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

        /** sampleSteps for the largest displacement bound of the motions. */
        unsigned stepsFor(double largest, double maxStep)
        {
            // Clamped before the cast (a cast of an out-of-range double is undefined).
            const double steps = std::min(std::ceil(largest / maxStep), 4e9);
            return steps >= 1.0 ? static_cast<unsigned>(steps) : 1u;
        }

        /** std::hypot(x, y) >= r, the same decision, from the squares unless they are within a
            relative 1e-9 of each other (far above their rounding, a few 1e-16), where hypot
            decides: hypot was most of prioritized planning's time. */
        bool hypotAtLeast(double x, double y, double r)
        {
            const double d2 = x * x + y * y, r2 = r * r;
            if (d2 > r2 * (1.0 + 1e-9))
                return true;
            if (d2 < r2 * (1.0 - 1e-9))
                return false;
            return std::hypot(x, y) >= r;
        }

        /** grownBox(m, t, grow) at the samples k = 0..steps (t = k / steps), visited in increasing
            k: its centre and heading, and its corners only when asked (the verdict of
            boxAxisGap needs none). The heading of a turning motion is the one of the
            sample before rotated by the turn per step (one sincos per motion instead of one per
            sample); a chain of at most maxRotations rotations is within about 1e-13 of the
            exact heading, far inside the verdict's margin, and corners() takes the exact one. A
            straight motion keeps its heading (at every t the one at t = 0: normalizeAngle(
            from.theta + t * 0)), a wait its corners too. The corners are those of
            corners(grownBox(m, t, grow)). */
        class SampledFootprint
        {
        public:
            /** `turn` is angleDifference(m.from.theta, m.to.theta), which the caller has made. */
            SampledFootprint(const FootprintMotion &m, double grow, unsigned steps, double turn)
              : m_(m)
              , halfLength_(0.5 * (m.length + 2.0 * grow))
              , halfWidth_(0.5 * (m.width + 2.0 * grow))
              , turn_(turn)
              , turns_(turn_ != 0.0)
              , waits_(!turns_ && m.from.x == m.to.x && m.from.y == m.to.y)
              , steps_(steps)
            {
            }

            /** Moves to sample k, with centre (x, y) (the formula of poseOnMotion). */
            void sample(unsigned k, double x, double y)
            {
                if (waits_ && ready_)
                    return;
                centre_ = {x, y};
                k_ = k;
                cornersMade_ = false;
                if (!ready_ || (turns_ && rotations_ + (k - at_) > maxRotations))
                {
                    at_ = k;
                    exactHeading();
                }
                else if (turns_)
                {
                    if (!rotationMade_) // the turn per step, once a rotation is needed
                    {
                        rotation_ = planners::heading(turn_ / steps_);
                        rotationMade_ = true;
                    }
                    exact_ = false;
                    for (; at_ < k; ++at_, ++rotations_)
                        heading_ = {heading_.c * rotation_.c - heading_.s * rotation_.s,
                                    heading_.s * rotation_.c + heading_.c * rotation_.s};
                }
                ready_ = true;
            }
            Vec2 centre() const
            {
                return centre_;
            }
            Heading heading() const
            {
                return heading_;
            }
            double halfLength() const
            {
                return halfLength_;
            }
            double halfWidth() const
            {
                return halfWidth_;
            }
            const BoxCorners &corners()
            {
                if (!cornersMade_)
                {
                    if (!exact_)
                        exactHeading();
                    // corners with a heading given do not read theta; twice a half extent is exact
                    corners_ =
                        planners::corners({{centre_.x, centre_.y, 0.0}, 2.0 * halfLength_, 2.0 * halfWidth_}, heading_);
                    cornersMade_ = true;
                }
                return corners_;
            }

        private:
            static constexpr unsigned maxRotations = 64;

            void exactHeading()
            {
                heading_ = planners::heading(poseOnMotion(m_.from, m_.to, static_cast<double>(at_) / steps_).theta);
                exact_ = true;
                rotations_ = 0;
            }

            const FootprintMotion &m_;
            double halfLength_, halfWidth_, turn_;
            bool turns_, waits_, ready_ = false, exact_ = false, cornersMade_ = false, rotationMade_ = false;
            unsigned steps_;
            unsigned k_ = 0;         // the sample
            unsigned at_ = 0;        // the sample heading_ belongs to
            unsigned rotations_ = 0; // since heading_ was exact
            Vec2 centre_{};
            Heading heading_{}, rotation_{};
            BoxCorners corners_{};
        };

        /** halfDiagonal of the footprint, remembered per thread for the last footprint of each
            side of motionsMayCollide: its millions of calls ask a few footprints, and hypot is slow. */
        double footprintReach(const FootprintMotion &m, int side)
        {
            struct Last
            {
                double length = std::numeric_limits<double>::quiet_NaN(),
                       width = std::numeric_limits<double>::quiet_NaN();
                double reach = 0.0;
            };
            thread_local Last last[2];
            Last &l = last[side];
            if (m.length != l.length || m.width != l.width)
                l = {m.length, m.width, halfDiagonal(m.length, m.width)};
            return l.reach;
        }

    } // namespace

    unsigned sampleSteps(const std::vector<FootprintMotion> &motions, double maxStep)
    {
        double largest = 0.0;
        for (const FootprintMotion &m : motions)
            largest = std::max(largest, bound(m));
        return stepsFor(largest, maxStep);
    }

    SweepSamples::SweepSamples(const std::vector<FootprintMotion> &motions, double maxStep)
      : motions_(motions)
      , steps_(sampleSteps(motions, maxStep))
    {
        inflation_.reserve(motions.size());
        for (const FootprintMotion &m : motions)
            inflation_.push_back(0.5 * bound(m) / steps_);
    }

    SingleSweepSampling singleSweepSampling(const FootprintMotion &m, double maxStep)
    {
        // sampleSteps and the constructor above, for motions = {m}
        const unsigned steps = stepsFor(std::max(0.0, bound(m)), maxStep);
        const double inflation = 0.5 * bound(m) / steps;
        return {steps, inflation, halfDiagonal(m.length + 2.0 * inflation, m.width + 2.0 * inflation)};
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
        return motionsMayCollide(a, footprintReach(a, 0), b, footprintReach(b, 1), maxStep);
    }

    bool motionsMayCollide(const FootprintMotion &a, double reachA, const FootprintMotion &b, double reachB,
                           double maxStep)
    {
        const Vec2 e = closestCentreOffset(a, b);
        if (hypotAtLeast(e.x, e.y, reachA + reachB))
            return false; // the bounding circles never meet
        // SweepSamples of {a, b}, the same arithmetic without its allocations (this runs in every
        // robot-robot check of prioritized planning and dRRT*).
        // Each turn once (displacementBound's, the sampling's and the skip's).
        const double turnA = angleDifference(a.from.theta, a.to.theta),
                     turnB = angleDifference(b.from.theta, b.to.theta);
        const double boundA = displacementBound(a.from, a.to, reachA, turnA),
                     boundB = displacementBound(b.from, b.to, reachB, turnB);
        const unsigned steps = stepsFor(std::max(std::max(0.0, boundA), boundB), maxStep);
        const double growA = 0.5 * boundA / steps, growB = 0.5 * boundB / steps;
        // Radii of circles holding the grown boxes: growing each side by g moves a corner by g sqrt 2
        // (no hypot; a little above the rounding, so still holding them).
        const double grownReachA = (reachA + growA * std::numbers::sqrt2) * (1.0 + 1e-12);
        const double grownReachB = (reachB + growB * std::numbers::sqrt2) * (1.0 + 1e-12);
        const double reach = grownReachA + grownReachB;
        // How far any point of one grown box moves against any point of the other from one sample
        // to the next (the centres' relative displacement and both turns at the grown reaches, per
        // step), rounded up: a sample apart by more than boxAxisGapMargin plus j times this leaves
        // the next j samples apart, so they are skipped. Relative, so that robots driving one way
        // side by side or in a queue need few samples.
        // (A square root, not hypot: its rounding is far below the 1e-9 added.)
        const double rx = (a.to.x - a.from.x) - (b.to.x - b.from.x), ry = (a.to.y - a.from.y) - (b.to.y - b.from.y);
        const double perStep =
            (std::sqrt(rx * rx + ry * ry) + std::abs(turnA) * grownReachA + std::abs(turnB) * grownReachB) / steps *
                (1.0 + 1e-9) +
            1e-12;
        SampledFootprint boxA(a, growA, steps, turnA), boxB(b, growB, steps, turnB);
        for (unsigned k = 0; k <= steps;)
        {
            const double t = static_cast<double>(k) / steps;
            const double ax = a.from.x + t * (a.to.x - a.from.x), ay = a.from.y + t * (a.to.y - a.from.y);
            const double bx = b.from.x + t * (b.to.x - b.from.x), by = b.from.y + t * (b.to.y - b.from.y);
            double apartBy;                            // a lower bound on the distance of the grown boxes at sample k
            if (hypotAtLeast(ax - bx, ay - by, reach)) // bounding circles apart
                apartBy = std::sqrt((ax - bx) * (ax - bx) + (ay - by) * (ay - by)) - reach;
            else
            {
                boxA.sample(k, ax, ay);
                boxB.sample(k, bx, by);
                apartBy = boxAxisGap(boxA.centre(), boxA.heading(), boxA.halfLength(), boxA.halfWidth(), boxB.centre(),
                                     boxB.heading(), boxB.halfLength(), boxB.halfWidth());
                if (apartBy < -boxAxisGapMargin ||
                    (apartBy <= boxAxisGapMargin && overlaps(boxA.corners(), boxB.corners())))
                    return true;
            }
            // (No skip when perStep is not a positive number: NaN input skips nothing.)
            const double skip = apartBy > boxAxisGapMargin && perStep > 0.0
                                    ? std::min((apartBy - boxAxisGapMargin) / perStep, 1.0 * (steps - k))
                                    : 0.0;
            k += 1 + static_cast<unsigned>(skip);
        }
        return false;
    }
} // namespace junction::planners
