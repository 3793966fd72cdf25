// Separating-axis tests and distances of Geometry.h against independent oracles: a sampling oracle
// (one-sided: a sampled interior point of one shape strictly inside the other proves an overlap)
// and an exact vertex-containment / edge-crossing oracle (two-sided).

#include "junction/planners/scenario/Geometry.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

using namespace junction::planners;

namespace
{
    double cross(Vec2 o, Vec2 a, Vec2 b)
    {
        return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    }

    /** Strictly inside a counter-clockwise convex polygon. */
    template <typename Poly> bool strictlyInside(Vec2 p, const Poly &poly)
    {
        for (std::size_t i = 0; i < poly.size(); ++i)
            if (cross(poly[i], poly[(i + 1) % poly.size()], p) <= 0.0)
                return false;
        return true;
    }

    bool properCrossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
    {
        const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
        return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
    }

    /** Exact for convex polygons in general position: interiors overlap iff a vertex (or the
        centroid) of one is strictly inside the other or two edges cross properly. */
    template <typename PA, typename PB> bool exactOracle(const PA &a, const PB &b)
    {
        auto centroid = [](const auto &poly)
        {
            Vec2 c{0, 0};
            for (const Vec2 &p : poly)
                c = {c.x + p.x / poly.size(), c.y + p.y / poly.size()};
            return c;
        };
        if (strictlyInside(centroid(a), b) || strictlyInside(centroid(b), a))
            return true;
        for (const Vec2 &p : a)
            if (strictlyInside(p, b))
                return true;
        for (const Vec2 &p : b)
            if (strictlyInside(p, a))
                return true;
        for (std::size_t i = 0; i < a.size(); ++i)
            for (std::size_t j = 0; j < b.size(); ++j)
                if (properCrossing(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()]))
                    return true;
        return false;
    }

    /** Sampling oracle: a grid of interior points of box a (in its own frame) strictly inside b. */
    template <typename PB> bool samplingOracle(const OrientedBox &a, const PB &b, int grid = 40)
    {
        const double c = std::cos(a.pose.theta), s = std::sin(a.pose.theta);
        for (int i = 0; i < grid; ++i)
            for (int j = 0; j < grid; ++j)
            {
                const double u = ((i + 0.5) / grid - 0.5) * a.length;
                const double v = ((j + 0.5) / grid - 0.5) * a.width;
                if (strictlyInside(Vec2{a.pose.x + c * u - s * v, a.pose.y + s * u + c * v}, b))
                    return true;
            }
        return false;
    }

    /** Minimum distance between boundary samples of the two shapes (an upper bound of the distance). */
    template <typename PA, typename PB> double sampledDistance(const PA &a, const PB &b, int perEdge = 100)
    {
        auto samples = [perEdge](const auto &poly)
        {
            std::vector<Vec2> out;
            for (std::size_t i = 0; i < poly.size(); ++i)
            {
                const Vec2 p = poly[i], q = poly[(i + 1) % poly.size()];
                for (int k = 0; k < perEdge; ++k)
                    out.push_back({p.x + (q.x - p.x) * k / perEdge, p.y + (q.y - p.y) * k / perEdge});
            }
            return out;
        };
        double best = std::numeric_limits<double>::infinity();
        const auto sa = samples(a), sb = samples(b);
        for (const Vec2 &p : sa)
            for (const Vec2 &q : sb)
                best = std::min(best, std::hypot(p.x - q.x, p.y - q.y));
        return best;
    }

    OrientedBox randomBox(std::mt19937_64 &rng)
    {
        std::uniform_real_distribution<double> pos(0.0, 4.0), ang(-std::numbers::pi, std::numbers::pi), len(0.3, 4.0),
            wid(0.2, 1.5);
        return {{pos(rng), pos(rng), ang(rng)}, len(rng), wid(rng)};
    }

    /** A random convex polygon: the hull of random points on a jittered circle, counter-clockwise. */
    Polygon randomConvex(std::mt19937_64 &rng)
    {
        std::uniform_real_distribution<double> pos(0.0, 6.0), rad(0.5, 2.5), u(0.0, 1.0);
        const Vec2 c{pos(rng), pos(rng)};
        const double r = rad(rng);
        const int n = 3 + static_cast<int>(u(rng) * 6);
        std::vector<double> angles;
        for (int i = 0; i < n; ++i)
            angles.push_back(u(rng) * 2.0 * std::numbers::pi);
        std::sort(angles.begin(), angles.end());
        Polygon p;
        for (double a : angles)
            p.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)}); // on a circle: convex
        return p;
    }

    template <typename T> std::vector<Vec2> asVector(const T &pts)
    {
        return {pts.begin(), pts.end()};
    }
} // namespace

TEST_CASE("geometry: corners are counter-clockwise around the pose", "[geometry]")
{
    const auto c = corners({{1.0, 2.0, std::numbers::pi / 2}, 4.0, 2.0});
    CHECK(c[0].x == Approx(2.0));
    CHECK(c[0].y == Approx(0.0).margin(1e-12));
    CHECK(c[2].x == Approx(0.0).margin(1e-12));
    CHECK(c[2].y == Approx(4.0));
    for (int i = 0; i < 4; ++i)
        CHECK(cross(c[i], c[(i + 1) % 4], c[(i + 2) % 4]) > 0.0);
}

TEST_CASE("geometry: box-box SAT matches the oracles on random pairs", "[geometry]")
{
    std::mt19937_64 rng(1);
    int overlapping = 0, sampledMisses = 0;
    const int pairs = 5000;
    for (int k = 0; k < pairs; ++k)
    {
        const OrientedBox a = randomBox(rng), b = randomBox(rng);
        const bool sat = overlaps(a, b);
        const auto ca = corners(a), cb = corners(b);
        REQUIRE(sat == exactOracle(ca, cb));
        REQUIRE(sat == overlaps(b, a));
        const bool sampled = samplingOracle(a, cb);
        if (sampled)
            REQUIRE(sat); // a sampled point inside proves the overlap
        if (sat && !sampled)
            ++sampledMisses; // overlap thinner than the sampling grid
        overlapping += sat;
    }
    CHECK(overlapping > pairs / 5);
    CHECK(overlapping < pairs * 4 / 5);
    CHECK(sampledMisses < pairs / 50);
}

TEST_CASE("geometry: boxAxisGap agrees with the SAT of the corners away from 0", "[geometry]")
{
    // Random pairs at the map's scale (centres up to 200 m out), and pairs placed within 1e-8 m
    // of touching along an axis, where the margin must hand the decision back.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> offset(-200.0, 200.0), tiny(-1e-8, 1e-8);
    constexpr double margin = boxAxisGapMargin;
    int decided[3] = {0, 0, 0}; // separated, overlapping, undecided
    for (int k = 0; k < 20000; ++k)
    {
        OrientedBox a = randomBox(rng), b = randomBox(rng);
        const double ox = offset(rng), oy = offset(rng);
        a.pose.x += ox, a.pose.y += oy, b.pose.x += ox, b.pose.y += oy;
        if (k % 2 == 1) // B side by side with A along A's length axis, almost touching
        {
            b.pose.theta = a.pose.theta;
            const double d = 0.5 * (a.length + b.length) + tiny(rng);
            b.pose.x = a.pose.x + d * std::cos(a.pose.theta);
            b.pose.y = a.pose.y + d * std::sin(a.pose.theta);
        }
        const Heading ha = heading(a.pose.theta), hb = heading(b.pose.theta);
        const double gap = boxAxisGap({a.pose.x, a.pose.y}, ha, 0.5 * a.length, 0.5 * a.width, {b.pose.x, b.pose.y}, hb,
                                      0.5 * b.length, 0.5 * b.width);
        const int verdict = gap > margin ? 1 : gap < -margin ? -1 : 0;
        const bool sat = overlaps(corners(a, ha), corners(b, hb));
        if (verdict > 0)
        {
            REQUIRE_FALSE(sat);
            REQUIRE(distance(a, b) >= gap - 1e-9); // apart by at least the gap
        }
        if (verdict < 0)
            REQUIRE(sat);
        ++decided[verdict > 0 ? 0 : verdict < 0 ? 1 : 2];
    }
    CHECK(decided[0] > 5000); // it decides most pairs either way
    CHECK(decided[1] > 1000);
    CHECK(decided[2] > 100); // and hands back the near-touching ones
    CHECK(decided[2] < 10000);
}

TEST_CASE("geometry: box-polygon SAT matches the oracles on random pairs", "[geometry]")
{
    std::mt19937_64 rng(2);
    int overlapping = 0;
    const int pairs = 5000;
    for (int k = 0; k < pairs; ++k)
    {
        const OrientedBox a = randomBox(rng);
        const Polygon p = randomConvex(rng);
        const bool sat = overlaps(a, p);
        REQUIRE(sat == exactOracle(asVector(corners(a)), p));
        if (samplingOracle(a, p))
            REQUIRE(sat);
        overlapping += sat;
    }
    CHECK(overlapping > pairs / 5);
}

TEST_CASE("geometry: touching boundaries do not overlap", "[geometry]")
{
    const OrientedBox a{{0.0, 0.0, 0.0}, 2.0, 2.0};
    CHECK_FALSE(overlaps(a, OrientedBox{{2.0, 0.0, 0.0}, 2.0, 2.0})); // shared edge
    CHECK_FALSE(overlaps(a, OrientedBox{{2.0, 2.0, 0.0}, 2.0, 2.0})); // shared corner
    CHECK(overlaps(a, OrientedBox{{1.999, 0.0, 0.0}, 2.0, 2.0}));
    CHECK(overlaps(a, OrientedBox{{0.0, 0.0, 0.3}, 2.0, 2.0})); // same centre
    CHECK_FALSE(overlaps(a, Polygon{{1, -1}, {3, -1}, {3, 1}, {1, 1}}));
}

TEST_CASE("geometry: distances match boundary sampling", "[geometry]")
{
    std::mt19937_64 rng(3);
    int separated = 0;
    for (int k = 0; k < 300; ++k)
    {
        const OrientedBox a = randomBox(rng), b = randomBox(rng);
        const Polygon p = randomConvex(rng);
        const double dBox = distance(a, b), dPoly = distance(a, p);
        if (overlaps(a, b))
            CHECK(dBox == 0.0);
        else
        {
            ++separated;
            const double sampled = sampledDistance(corners(a), corners(b));
            CHECK(dBox <= sampled + 1e-12); // the exact distance is a lower bound
            // Samples every <= 4/100 along each edge: each nearest point is within 0.02 of one.
            CHECK(sampled - dBox <= 0.04 + 1e-9);
        }
        if (overlaps(a, p))
            CHECK(dPoly == 0.0);
        else
            CHECK(dPoly <= sampledDistance(corners(a), p) + 1e-12);
    }
    CHECK(separated > 50);
}

TEST_CASE("geometry: angles", "[geometry]")
{
    CHECK(normalizeAngle(3.0 * std::numbers::pi) == Approx(std::numbers::pi));
    CHECK(normalizeAngle(-std::numbers::pi) == Approx(std::numbers::pi));
    CHECK(normalizeAngle(-3.141593) == Approx(-3.141593 + 2.0 * std::numbers::pi));
    CHECK(normalizeAngle(7.0) == Approx(7.0 - 2.0 * std::numbers::pi));
    CHECK(angleDifference(3.0, -3.0) == Approx(2.0 * std::numbers::pi - 6.0));
    CHECK(angleDifference(-3.0, 3.0) == Approx(6.0 - 2.0 * std::numbers::pi));
}
