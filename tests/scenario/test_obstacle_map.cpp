// ObstacleMap (R-tree + exact SAT) against a brute-force check of every obstacle.

#include "junction/planners/scenario/ObstacleMap.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

using namespace junction::planners;

namespace
{
    /** A city of square-ish blocks with random rotated convex quads: hundreds of obstacles. */
    MapSpec randomMap(std::mt19937_64 &rng, int count)
    {
        MapSpec map{100.0, 80.0, {}};
        std::uniform_real_distribution<double> px(0.0, 100.0), py(0.0, 80.0), size(0.5, 3.0),
            ang(0.0, 2.0 * std::numbers::pi);
        for (int k = 0; k < count; ++k)
        {
            const double cx = px(rng), cy = py(rng), a = ang(rng), w = size(rng), h = size(rng);
            const double c = std::cos(a), s = std::sin(a);
            Polygon p;
            for (auto [u, v] : {std::pair{-w, -h}, {w, -h}, {w, h}, {-w, h}})
                p.push_back({cx + c * u - s * v, cy + s * u + c * v});
            map.obstacles.push_back(p);
        }
        return map;
    }

    bool bruteValid(const MapSpec &map, const OrientedBox &box)
    {
        for (const Vec2 &c : corners(box))
            if (c.x < 0.0 || c.y < 0.0 || c.x > map.width || c.y > map.height)
                return false;
        for (const Polygon &p : map.obstacles)
            if (overlaps(box, p))
                return false;
        return true;
    }

    double bruteClearance(const MapSpec &map, const OrientedBox &box)
    {
        if (!bruteValid(map, box))
            return 0.0;
        double best = std::numeric_limits<double>::infinity();
        for (const Vec2 &c : corners(box))
            best = std::min({best, c.x, c.y, map.width - c.x, map.height - c.y});
        for (const Polygon &p : map.obstacles)
            best = std::min(best, distance(box, p));
        return best;
    }
} // namespace

TEST_CASE("map checker: matches brute force on a map with 300 obstacles", "[map]")
{
    std::mt19937_64 rng(11);
    const MapSpec map = randomMap(rng, 300);
    const ObstacleMap checker(map);
    std::uniform_real_distribution<double> px(-2.0, 102.0), py(-2.0, 82.0), ang(-std::numbers::pi, std::numbers::pi);
    int valid = 0, invalid = 0;
    for (int k = 0; k < 4000; ++k)
    {
        const OrientedBox box{{px(rng), py(rng), ang(rng)}, 3.2, 0.8};
        const bool expected = bruteValid(map, box);
        REQUIRE(checker.isValid(box) == expected);
        const int hit = checker.overlappingObstacle(box);
        if (hit >= 0)
            CHECK(overlaps(box, map.obstacles[static_cast<std::size_t>(hit)]));
        if (k % 8 == 0)
            REQUIRE(checker.clearance(box) == Approx(bruteClearance(map, box)).margin(1e-12));
        expected ? ++valid : ++invalid;
    }
    CHECK(valid > 500);
    CHECK(invalid > 500);
}

TEST_CASE("map checker: border, empty map and touching", "[map]")
{
    const ObstacleMap empty(MapSpec{10.0, 5.0, {}});
    CHECK(empty.isValid({{5.0, 2.5, 0.0}, 3.2, 0.8}));
    CHECK(empty.isValid({{1.6, 0.4, 0.0}, 3.2, 0.8})); // touching two borders
    CHECK_FALSE(empty.isValid({{1.5, 2.5, 0.0}, 3.2, 0.8}));
    CHECK_FALSE(empty.insideMap({{5.0, 4.7, 0.0}, 3.2, 0.8}));
    CHECK(empty.overlappingObstacle({{5.0, 2.5, 0.0}, 3.2, 0.8}) == -1);
    CHECK(empty.clearance({{5.0, 2.5, 0.0}, 3.2, 0.8}) == Approx(2.1));

    const ObstacleMap one(MapSpec{10.0, 10.0, {{{4, 4}, {6, 4}, {6, 6}, {4, 6}}}});
    CHECK(one.isValid({{2.4, 5.0, 0.0}, 3.2, 0.8})); // front touches the block
    CHECK_FALSE(one.isValid({{2.5, 5.0, 0.0}, 3.2, 0.8}));
    CHECK(one.overlappingObstacle({{2.5, 5.0, 0.0}, 3.2, 0.8}) == 0);
    CHECK(one.clearance({{2.0, 5.0, 0.0}, 3.2, 0.8}) == Approx(0.4));
}
