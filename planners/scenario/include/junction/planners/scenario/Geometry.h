#pragma once
// Plane geometry for robot footprints and obstacles: exact separating-axis tests.

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace junction::planners
{
    struct Vec2
    {
        double x = 0.0;
        double y = 0.0;
    };

    /** A convex polygon, vertices counter-clockwise. */
    using Polygon = std::vector<Vec2>;

    struct Pose
    {
        double x = 0.0;
        double y = 0.0;
        double theta = 0.0;
    };

    /** A robot footprint: a rectangle centred at a pose, `length` along the heading. */
    struct OrientedBox
    {
        Pose pose;
        double length = 3.2;
        double width = 0.8;
    };

    /** Corners counter-clockwise. */
    using BoxCorners = std::array<Vec2, 4>;
    BoxCorners corners(const OrientedBox &box);
    /** The cosine and sine of a heading, as corners() computes them. */
    struct Heading
    {
        double c, s;
    };
    Heading heading(double theta);
    /** corners(box) with heading(box.pose.theta) given: computed once for many boxes of one
        heading (the samples of a straight motion); the same corners. */
    BoxCorners corners(const OrientedBox &box, Heading h);

    /** Exact SAT: true when the interiors overlap (touching boundaries do not collide). */
    bool overlaps(const OrientedBox &a, const OrientedBox &b);
    bool overlaps(const OrientedBox &box, const Polygon &convex);
    /** The same for a box given by its corners (computed once for several obstacles). */
    bool overlaps(const BoxCorners &box, const Polygon &convex);
    bool overlaps(const BoxCorners &a, const BoxCorners &b);

    /** The separating-axis test of two boxes from their centres, headings and half extents (all
        positive): the largest over their four axes of the gap between their projections
        (negative: the least overlap). Above 0 the boxes are apart by at least it (a projection
        never exceeds the distance); below 0 they overlap. Farther from 0 than boxAxisGapMargin,
        overlaps() of their corners decides the same: its axes are these up to rounding, which for
        sides of 0.1 m or more and coordinates up to 1e5 m stays near 1e-12 m. Nearer, leave the
        decision to overlaps(). A quarter of its arithmetic: the robot-robot checks of prioritized
        planning and dRRT* make millions. */
    double boxAxisGap(Vec2 centreA, Heading a, double halfLengthA, double halfWidthA, Vec2 centreB, Heading b,
                      double halfLengthB, double halfWidthB);
    /** The band around 0 in which boxAxisGap leaves the decision to overlaps(). */
    constexpr double boxAxisGapMargin = 1e-9;

    /** Euclidean distance between the two shapes; 0 when they overlap. */
    double distance(const OrientedBox &a, const OrientedBox &b);
    double distance(const OrientedBox &box, const Polygon &convex);
    double distance(const BoxCorners &box, const Polygon &convex);
    /** distance(), or -1 when the interiors overlap: overlaps() and distance() in one test. */
    double gap(const BoxCorners &a, const BoxCorners &b);
    double gap(const BoxCorners &box, const Polygon &convex);

    /** Normalizes an angle to (-pi, pi]. Inline: the sweeps and the validator call it millions of
        times per solve. */
    inline double normalizeAngle(double a)
    {
        // Already in range: remainder would give a itself (its quotient rounds to 0, the ties at
        // +-pi to even), and it is slow; most angles here are differences of nearby headings.
        if (a > -std::numbers::pi && a <= std::numbers::pi)
            return a;
        a = std::remainder(a, 2.0 * std::numbers::pi); // in [-pi, pi]
        return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
    }
    /** Shortest signed angle from a to b, in (-pi, pi]. */
    inline double angleDifference(double a, double b)
    {
        return normalizeAngle(b - a);
    }
} // namespace junction::planners
