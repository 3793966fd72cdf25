// SweepSamples, the one sampling of the conservative checks (FootprintSweep.h).

#include "junction/planners/scenario/FootprintSweep.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

using namespace junction::planners;

TEST_CASE("footprint sweep: samples are equal steps with each footprint grown by D / (2n)", "[sweep]")
{
    const std::vector<FootprintMotion> motions{{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.5}, 3.2, 0.8},
                                               {{5.0, 5.0, 1.0}, {5.0, 5.0, 1.0}, 2.0, 1.0}};
    const double maxStep = 0.1;
    const SweepSamples samples(motions, maxStep);
    const unsigned n = sampleSteps(motions, maxStep);
    REQUIRE(samples.steps() == n);
    const double d0 = displacementBound(motions[0].from, motions[0].to, halfDiagonal(3.2, 0.8));
    CHECK(d0 / n <= maxStep);
    CHECK(samples.inflation(0) == 0.5 * d0 / n);
    CHECK(samples.inflation(1) == 0.0); // a wait is not grown
    CHECK(samples.grownReach(0) == halfDiagonal(3.2 + d0 / n, 0.8 + d0 / n));
    for (unsigned k = 0; k <= n; ++k)
    {
        const OrientedBox box = samples.footprint(0, k);
        const Pose p = poseOnMotion(motions[0].from, motions[0].to, static_cast<double>(k) / n);
        CHECK(box.pose.x == p.x);
        CHECK(box.pose.y == p.y);
        CHECK(box.pose.theta == p.theta);
        CHECK(box.length == 3.2 + 2.0 * samples.inflation(0));
        CHECK(samples.footprint(1, k).length == 2.0);
    }
}

TEST_CASE("footprint sweep: one motion's sampling without SweepSamples gives its very values", "[sweep]")
{
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> pos(-20.0, 20.0), turn(-3.0, 3.0), step(0.01, 0.5);
    for (int trial = 0; trial < 500; ++trial)
    {
        const Pose from{pos(gen), pos(gen), turn(gen)};
        // moves, turns, both, and a wait
        const Pose to = trial % 4 == 3   ? from
                        : trial % 4 == 2 ? Pose{from.x, from.y, turn(gen)}
                                         : Pose{from.x + 0.3 * pos(gen), from.y + 0.3 * pos(gen),
                                                trial % 4 == 1 ? from.theta : turn(gen)};
        const std::vector<FootprintMotion> motions{{from, to, 1.0 + 0.1 * (trial % 30), 0.5 + 0.05 * (trial % 20)}};
        const double maxStep = step(gen);
        const SweepSamples samples(motions, maxStep);
        const SingleSweepSampling single = singleSweepSampling(motions[0], maxStep);
        REQUIRE(single.steps == samples.steps());
        REQUIRE(single.inflation == samples.inflation(0)); // bit for bit
        REQUIRE(single.grownReach == samples.grownReach(0));
    }
}

TEST_CASE("footprint sweep: the walk visits samples in order and stops at the first refused", "[sweep]")
{
    const std::vector<FootprintMotion> motions{{{0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 3.2, 0.8}};
    const SweepSamples samples(motions, 0.1);
    REQUIRE(samples.steps() == 20);
    std::vector<unsigned> seen;
    auto upTo = [&](unsigned last)
    {
        seen.clear();
        return samples.firstRejected(
            [&](unsigned k, const std::vector<OrientedBox> &boxes)
            {
                seen.push_back(k);
                CHECK(boxes.size() == 1);
                CHECK(boxes[0].pose.x == samples.footprint(0, k).pose.x);
                return k < last;
            });
    };
    CHECK(upTo(7) == 7);
    CHECK(seen == std::vector<unsigned>{0, 1, 2, 3, 4, 5, 6, 7});
    CHECK(upTo(100) == 21); // every sample accepted: n + 1
    CHECK(seen.size() == 21);
}

TEST_CASE("footprint sweep: the squared broad phase agrees with the closest approach", "[sweep]")
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> pos(0.0, 10.0), ang(-3.0, 3.0), reach(0.5, 6.0);
    for (int k = 0; k < 2000; ++k)
    {
        const FootprintMotion a{{pos(rng), pos(rng), ang(rng)}, {pos(rng), pos(rng), ang(rng)}, 3.2, 0.8};
        const FootprintMotion b{{pos(rng), pos(rng), ang(rng)}, {pos(rng), pos(rng), ang(rng)}, 3.2, 0.8};
        const double r = reach(rng);
        const double d = closestCentreApproach(a, b);
        if (std::abs(d - r) > 1e-9)
            CHECK(centresStayApart(a, b, r) == (d >= r));
    }
}

TEST_CASE("footprint sweep: motionsMayCollide decides as the corners' SAT over SweepSamples", "[sweep]")
{
    // Its verdicts from centres and headings, the headings of turning motions by rotation, must
    // give the decisions of the plain sampling: every sample's grown boxes, overlaps() of them,
    // once the bounding circles of the footprints themselves can meet (else they never collide).
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> pos(-2.0, 2.0), turn(-3.1, 3.1), far(-150.0, 150.0), step(0.01, 0.3);
    auto motion = [&](double ox, double oy, int kind)
    {
        const Pose from{ox + pos(gen), oy + pos(gen), turn(gen)};
        const Pose to = kind == 3   ? from
                        : kind == 2 ? Pose{from.x, from.y, turn(gen)}
                                    : Pose{from.x + pos(gen), from.y + pos(gen), kind == 1 ? from.theta : turn(gen)};
        return FootprintMotion{from, to, 1.0 + 0.1 * (kind + 1), 0.5 + 0.1 * kind};
    };
    int collide = 0;
    const int trials = 4000;
    for (int trial = 0; trial < trials; ++trial)
    {
        const double ox = far(gen), oy = far(gen);
        const FootprintMotion a = motion(ox, oy, trial % 4), b = motion(ox, oy, (trial / 4) % 4);
        const double maxStep = step(gen);
        const std::vector<FootprintMotion> both{a, b};
        const SweepSamples samples(both, maxStep);
        const bool circlesMeet =
            closestCentreApproach(a, b) < halfDiagonal(a.length, a.width) + halfDiagonal(b.length, b.width);
        const bool oracle =
            circlesMeet && samples.firstRejected([](unsigned, const std::vector<OrientedBox> &boxes)
                                                 { return !overlaps(boxes[0], boxes[1]); }) <= samples.steps();
        REQUIRE(motionsMayCollide(a, b, maxStep) == oracle);
        collide += oracle;
    }
    CHECK(collide > trials / 5); // both answers are exercised
    CHECK(collide < trials * 4 / 5);
}

TEST_CASE("footprint sweep: motionsMayCollide at touching, at a late contact, over long turns and in a queue",
          "[sweep]")
{
    // Constructed cases the random pairs rarely reach, each against the plain sampling.
    auto plain = [](const FootprintMotion &a, const FootprintMotion &b, double maxStep)
    {
        if (closestCentreApproach(a, b) >= halfDiagonal(a.length, a.width) + halfDiagonal(b.length, b.width))
            return false;
        const std::vector<FootprintMotion> both{a, b};
        const SweepSamples samples(both, maxStep);
        return samples.firstRejected([](unsigned, const std::vector<OrientedBox> &boxes)
                                     { return !overlaps(boxes[0], boxes[1]); }) <= samples.steps();
    };
    const double maxStep = 0.1;
    int collide = 0, cases = 0;
    // Side by side along x, the lateral gap between the grown boxes at -1e-10, 0, 1e-10 and 1e-3.
    for (const double gap : {-1e-10, 0.0, 1e-10, 1e-3})
        for (const double theta : {0.0, 0.7})
        {
            const double c = std::cos(theta), s = std::sin(theta);
            const FootprintMotion a{{0.0, 0.0, theta}, {10.0 * c, 10.0 * s, theta}, 3.2, 0.8};
            const SingleSweepSampling one = singleSweepSampling(a, maxStep);
            const double d = 0.8 + 2.0 * one.inflation + gap; // widths of both grown boxes, plus the gap
            const FootprintMotion b{{-s * d, c * d, theta}, {10.0 * c - s * d, 10.0 * s + c * d, theta}, 3.2, 0.8};
            REQUIRE(motionsMayCollide(a, b, maxStep) == plain(a, b, maxStep));
            collide += plain(a, b, maxStep), ++cases;
        }
    // Head on, apart for all samples but the last few.
    for (const double end : {4.0, 3.3, 3.2 + 1e-10, 3.1})
    {
        const FootprintMotion a{{-40.0, 0.0, 0.0}, {-end / 2.0, 0.0, 0.0}, 3.2, 0.8};
        const FootprintMotion b{{40.0, 0.0, 3.14159}, {end / 2.0, 0.0, 3.14159}, 3.2, 0.8};
        REQUIRE(motionsMayCollide(a, b, maxStep) == plain(a, b, maxStep));
        collide += plain(a, b, maxStep), ++cases;
    }
    // A long turn in place beside a parked box, at fine steps: hundreds of rotations between samples.
    for (const double x : {2.0, 1.9, 1.7, 1.2})
    {
        const FootprintMotion a{{0.0, 0.0, 0.0}, {0.0, 0.0, 3.0}, 3.2, 0.8};
        const FootprintMotion b{{x, 1.0, 1.5707963}, {x, 1.0, 1.5707963}, 3.2, 0.8};
        for (const double fine : {0.01, 0.003})
        {
            REQUIRE(motionsMayCollide(a, b, fine) == plain(a, b, fine));
            collide += plain(a, b, fine), ++cases;
        }
    }
    // In a queue along x (the samples skipped by the small relative motion): a follower closing on
    // its leader to end-to-end gaps between the grown boxes of 0.05, 1e-10 and -1e-10 at the very
    // end, and one at a constant such gap, the leader 5 m ahead with a slight turn.
    for (const double gap : {0.05, 1e-10, -1e-10})
        for (const bool closing : {true, false})
        {
            const FootprintMotion lead{{5.0, 0.0, 0.0}, {15.0, 0.0, closing ? 0.0 : 1e-3}, 3.2, 0.8};
            const SingleSweepSampling one = singleSweepSampling(lead, maxStep);
            const double d = 3.2 + 2.0 * one.inflation + gap; // the lengths of both grown boxes, plus the gap
            const FootprintMotion follow{{closing ? 5.0 - d - 0.5 : 5.0 - d, 0.0, 0.0}, {15.0 - d, 0.0, 0.0}, 3.2, 0.8};
            REQUIRE(motionsMayCollide(lead, follow, maxStep) == plain(lead, follow, maxStep));
            REQUIRE(motionsMayCollide(follow, lead, maxStep) == plain(follow, lead, maxStep));
            collide += plain(lead, follow, maxStep), ++cases;
        }
    CHECK(collide > 0);
    CHECK(collide < cases);
}
