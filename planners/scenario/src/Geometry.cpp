#include "junction/planners/scenario/Geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace junction::planners
{
    namespace
    {
        double dot(Vec2 a, Vec2 b)
        {
            return a.x * b.x + a.y * b.y;
        }

        Vec2 sub(Vec2 a, Vec2 b)
        {
            return {a.x - b.x, a.y - b.y};
        }

        /** Projects a polygon on an axis. */
        std::pair<double, double> project(std::span<const Vec2> poly, Vec2 axis)
        {
            double lo = std::numeric_limits<double>::infinity();
            double hi = -lo;
            for (const Vec2 &p : poly)
            {
                const double d = dot(p, axis);
                lo = std::min(lo, d);
                hi = std::max(hi, d);
            }
            return {lo, hi};
        }

        /** True when some edge normal of `edges` separates a and b (touching counts as separated). */
        bool separatedByEdgesOf(std::span<const Vec2> edges, std::span<const Vec2> a, std::span<const Vec2> b)
        {
            for (std::size_t i = 0; i < edges.size(); ++i)
            {
                const Vec2 e = sub(edges[(i + 1) % edges.size()], edges[i]);
                const Vec2 axis{-e.y, e.x};
                const auto [alo, ahi] = project(a, axis);
                const auto [blo, bhi] = project(b, axis);
                if (ahi <= blo || bhi <= alo)
                    return true;
            }
            return false;
        }

        bool convexOverlap(std::span<const Vec2> a, std::span<const Vec2> b)
        {
            return !separatedByEdgesOf(a, a, b) && !separatedByEdgesOf(b, a, b);
        }

        /** p less the closest point to p of the segment ab. */
        Vec2 pointSegmentOffset(Vec2 p, Vec2 a, Vec2 b)
        {
            const Vec2 ab = sub(b, a);
            const double len2 = dot(ab, ab);
            const double t = len2 > 0.0 ? std::clamp(dot(sub(p, a), ab) / len2, 0.0, 1.0) : 0.0;
            const Vec2 q{a.x + t * ab.x, a.y + t * ab.y};
            return {p.x - q.x, p.y - q.y};
        }

        /** Distance between disjoint convex polygons: the minimum over vertex-edge pairs of the
            offsets' hypot. hypot is slow, so the squared lengths find the minimum first; hypot is
            taken only of the offsets whose squares are within a relative 1e-6 of it (rounding
            moves a square by a few 1e-16), which hold the smallest hypot: the same value as the
            minimum of every hypot. */
        double disjointDistance(std::span<const Vec2> a, std::span<const Vec2> b)
        {
            auto visit = [&](auto &&f)
            {
                for (int pass = 0; pass < 2; ++pass)
                {
                    const auto &p = pass == 0 ? a : b;
                    const auto &q = pass == 0 ? b : a;
                    for (std::size_t i = 0; i < q.size(); ++i)
                    {
                        const Vec2 from = q[i], to = q[(i + 1) % q.size()];
                        for (const Vec2 &v : p)
                            f(pointSegmentOffset(v, from, to));
                    }
                }
            };
            // The offsets are kept on the stack for small shapes (two boxes: 32), else made twice.
            std::array<Vec2, 64> kept;
            const bool keep = 2 * a.size() * b.size() <= kept.size();
            std::size_t count = 0;
            double smallest = std::numeric_limits<double>::infinity();
            visit(
                [&](Vec2 e)
                {
                    smallest = std::min(smallest, e.x * e.x + e.y * e.y);
                    if (keep)
                        kept[count++] = e;
                });
            const double limit = smallest * (1.0 + 1e-6) + 1e-300; // and squares lost to underflow
            double best = std::numeric_limits<double>::infinity();
            auto take = [&](Vec2 e)
            {
                if (e.x * e.x + e.y * e.y <= limit || !std::isfinite(limit))
                    best = std::min(best, std::hypot(e.x, e.y));
            };
            if (keep)
                std::for_each(kept.begin(), kept.begin() + static_cast<std::ptrdiff_t>(count), take);
            else
                visit(take);
            return best;
        }

        double convexDistance(std::span<const Vec2> a, std::span<const Vec2> b)
        {
            return convexOverlap(a, b) ? 0.0 : disjointDistance(a, b);
        }

        double convexGap(std::span<const Vec2> a, std::span<const Vec2> b)
        {
            return convexOverlap(a, b) ? -1.0 : disjointDistance(a, b);
        }
    } // namespace

    Heading heading(double theta)
    {
        return {std::cos(theta), std::sin(theta)};
    }

    BoxCorners corners(const OrientedBox &box)
    {
        return corners(box, heading(box.pose.theta));
    }

    BoxCorners corners(const OrientedBox &box, Heading h)
    {
        const double c = h.c;
        const double s = h.s;
        const double hl = 0.5 * box.length;
        const double hw = 0.5 * box.width;
        const Vec2 u{c * hl, s * hl};  // half extent along the heading
        const Vec2 v{-s * hw, c * hw}; // half extent along the left normal
        const Vec2 o{box.pose.x, box.pose.y};
        return {Vec2{o.x - u.x - v.x, o.y - u.y - v.y}, Vec2{o.x + u.x - v.x, o.y + u.y - v.y},
                Vec2{o.x + u.x + v.x, o.y + u.y + v.y}, Vec2{o.x - u.x + v.x, o.y - u.y + v.y}};
    }

    bool overlaps(const OrientedBox &a, const OrientedBox &b)
    {
        return convexOverlap(corners(a), corners(b));
    }

    bool overlaps(const OrientedBox &box, const Polygon &convex)
    {
        return convexOverlap(corners(box), convex);
    }

    bool overlaps(const BoxCorners &box, const Polygon &convex)
    {
        return convexOverlap(box, convex);
    }

    bool overlaps(const BoxCorners &a, const BoxCorners &b)
    {
        return convexOverlap(a, b);
    }

    double boxAxisGap(Vec2 centreA, Heading a, double halfLengthA, double halfWidthA, Vec2 centreB, Heading b,
                      double halfLengthB, double halfWidthB)
    {
        const double dx = centreB.x - centreA.x, dy = centreB.y - centreA.y;
        // The cosine and sine of B's heading relative to A's: B's axes on A's.
        const double cr = std::abs(a.c * b.c + a.s * b.s), sr = std::abs(a.c * b.s - a.s * b.c);
        // Per axis (A's length and width, B's length and width): centre distance less both radii.
        return std::max({std::abs(dx * a.c + dy * a.s) - halfLengthA - halfLengthB * cr - halfWidthB * sr,
                         std::abs(dy * a.c - dx * a.s) - halfWidthA - halfLengthB * sr - halfWidthB * cr,
                         std::abs(dx * b.c + dy * b.s) - halfLengthB - halfLengthA * cr - halfWidthA * sr,
                         std::abs(dy * b.c - dx * b.s) - halfWidthB - halfLengthA * sr - halfWidthA * cr});
    }

    double distance(const OrientedBox &a, const OrientedBox &b)
    {
        return convexDistance(corners(a), corners(b));
    }

    double distance(const OrientedBox &box, const Polygon &convex)
    {
        return convexDistance(corners(box), convex);
    }

    double distance(const BoxCorners &box, const Polygon &convex)
    {
        return convexDistance(box, convex);
    }

    double gap(const BoxCorners &a, const BoxCorners &b)
    {
        return convexGap(a, b);
    }

    double gap(const BoxCorners &box, const Polygon &convex)
    {
        return convexGap(box, convex);
    }
} // namespace junction::planners
