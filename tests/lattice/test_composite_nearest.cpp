// CompositeNearest: the blocked scan for dRRT*'s nearest node gives the node of the plain scan.

#include "junction/planners/lattice/CompositeNearest.h"

#include <catch2/catch.hpp>
#include <limits>
#include <random>
#include <vector>

using namespace junction::planners;

namespace
{
    /** dRRT*'s scan before CompositeNearest: node order, early exit per node, strict improvement. */
    std::size_t plainNearest(const std::vector<Vec2> &nodes, std::size_t robots, const std::vector<Vec2> &sample)
    {
        std::size_t best = 0;
        double bestD = std::numeric_limits<double>::infinity();
        for (std::size_t n = 0; n * robots < nodes.size(); ++n)
        {
            const Vec2 *p = &nodes[n * robots];
            double d = 0.0;
            for (std::size_t i = 0; i < robots && d < bestD; ++i)
            {
                const double dx = p[i].x - sample[i].x, dy = p[i].y - sample[i].y;
                d += dx * dx + dy * dy;
            }
            if (d < bestD)
            {
                bestD = d;
                best = n;
            }
        }
        return best;
    }
} // namespace

TEST_CASE("composite nearest: the plain scan's node on random trees, ties to the first node", "[nearest]")
{
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> coordinate(-40.0, 40.0);
    std::uniform_int_distribution<int> grid(-3, 3); // few distinct points: many exact ties
    std::size_t checked = 0, nonzero = 0;
    for (const std::size_t robots : {1u, 3u, 4u, 5u, 10u, 24u})
        for (const bool ties : {false, true})
        {
            CompositeNearest scan(robots);
            std::vector<Vec2> nodes;
            for (std::size_t size = 1; size <= 70; ++size)
            {
                std::vector<Vec2> node(robots);
                for (Vec2 &p : node)
                    p = ties ? Vec2{1.0 * grid(rng), 1.0 * grid(rng)} : Vec2{coordinate(rng), coordinate(rng)};
                scan.add(node.data());
                nodes.insert(nodes.end(), node.begin(), node.end());
                REQUIRE(scan.size() == size);
                for (int k = 0; k < 20; ++k)
                {
                    std::vector<Vec2> sample(robots);
                    for (Vec2 &p : sample)
                        p = ties ? Vec2{0.5 * grid(rng), 0.5 * grid(rng)} : Vec2{coordinate(rng), coordinate(rng)};
                    const std::size_t expected = plainNearest(nodes, robots, sample);
                    INFO("robots " << robots << ", nodes " << size << ", ties " << ties);
                    REQUIRE(scan.nearest(sample.data()) == expected);
                    ++checked;
                    nonzero += expected > 0 ? 1 : 0;
                }
            }
        }
    CHECK(checked == 6 * 2 * 70 * 20);
    CHECK(nonzero > checked / 2); // the answers are spread over the nodes, not all the first
}

TEST_CASE("composite nearest: clear keeps the robots, an empty scan answers node 0", "[nearest]")
{
    CompositeNearest scan(2);
    const std::vector<Vec2> sample{{0.0, 0.0}, {0.0, 0.0}};
    CHECK(scan.nearest(sample.data()) == 0);
    const std::vector<Vec2> far{{9.0, 9.0}, {9.0, 9.0}}, near{{1.0, 0.0}, {0.0, 1.0}};
    scan.add(far.data());
    scan.add(near.data());
    CHECK(scan.nearest(sample.data()) == 1);
    scan.clear();
    CHECK(scan.size() == 0);
    CHECK(scan.robots() == 2);
    scan.add(near.data());
    scan.add(far.data());
    CHECK(scan.nearest(sample.data()) == 0);
}
