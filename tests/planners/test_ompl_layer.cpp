// OMPL layer: robot and composite spaces, validity checkers, and motion validators that never miss a
// collision a dense exact check finds.

#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/MotionValidators.h"
#include "junction/planners/StateSpaces.h"
#include "junction/planners/ValidityCheckers.h"
#include "junction/planners/scenario/FootprintSweep.h"
#include "junction/planners/scenario/ObstacleMap.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <random>

using namespace junction::planners;
namespace ob = ompl::base;

namespace
{
    /** A finer resolution than the default (FootprintSweep.h): these tests check the validators near contact. */
    constexpr double fineStep = 0.05;

    /** Three robots on a 20 x 20 map with one block in the middle: collisions are frequent. */
    Scenario crowdedScenario()
    {
        Scenario s;
        s.name = "crowded";
        s.map.width = s.map.height = 20.0;
        s.map.obstacles.push_back({{8, 8}, {12, 8}, {12, 12}, {8, 12}});
        for (int i = 0; i < 3; ++i)
        {
            RobotSpec r;
            r.id = std::string("r").append(std::to_string(i + 1));
            r.length = i == 2 ? 2.0 : 3.2;
            r.width = i == 2 ? 1.2 : 0.8;
            r.start = {2.0 + 5.0 * i, 2.0, 0.0};
            r.goal = {2.0 + 5.0 * i, 18.0, 0.0};
            r.reference = {{r.start.x, r.start.y}, {r.goal.x, r.goal.y}};
            s.robots.push_back(r);
        }
        return s;
    }

    /** Dense exact reference: 4000 samples of the synchronized motion, exact tests, no inflation. */
    bool denseCollides(const ObstacleMap &map, const std::vector<FootprintMotion> &motions)
    {
        const int samples = 4000;
        for (int k = 0; k <= samples; ++k)
        {
            const double t = static_cast<double>(k) / samples;
            std::vector<OrientedBox> boxes;
            for (const FootprintMotion &m : motions)
                boxes.push_back({poseOnMotion(m.from, m.to, t), m.length, m.width});
            for (std::size_t i = 0; i < boxes.size(); ++i)
            {
                if (!map.isValid(boxes[i]))
                    return true;
                for (std::size_t j = i + 1; j < boxes.size(); ++j)
                    if (overlaps(boxes[i], boxes[j]))
                        return true;
            }
        }
        return false;
    }

    Pose randomPose(std::mt19937_64 &rng, double lo, double hi)
    {
        std::uniform_real_distribution<double> u(lo, hi), a(-std::numbers::pi, std::numbers::pi);
        return {u(rng), u(rng), a(rng)};
    }
} // namespace

TEST_CASE("ompl layer: composite space of SE(2) robots", "[ompl]")
{
    const Scenario s = resolveScenario("paper-3");
    auto space = makeCompositeSpace(s);
    REQUIRE(space->getSubspaceCount() == s.robots.size());
    CHECK(space->isLocked());
    for (std::size_t i = 0; i < s.robots.size(); ++i)
    {
        auto se2 = space->getSubspace(i)->as<ob::SE2StateSpace>();
        CHECK(se2->getBounds().high[0] == s.map.width);
        CHECK(se2->getBounds().low[1] == 0.0);
        CHECK(space->getSubspaceWeight(i) == 1.0);
        CHECK(se2->getName() == "robot-" + s.robots[i].id);
    }
    ob::ScopedState<> a(space), b(space), mid(space);
    setCompositeStart(s, a.get());
    setCompositeGoal(s, b.get());
    for (std::size_t i = 0; i < s.robots.size(); ++i)
    {
        CHECK(robotPose(a.get(), i).x == s.robots[i].start.x);
        CHECK(std::abs(angleDifference(robotPose(b.get(), i).theta, s.robots[i].goal.theta)) < 1e-12);
    }
    CHECK(space->satisfiesBounds(a.get()));
    CHECK(space->satisfiesBounds(b.get()));
    // SO2 refuses pi itself, the heading of a robot driving west in (-pi, pi].
    ob::ScopedState<> west(space);
    setCompositeStart(s, west.get());
    setRobotPose(west.get(), 0, {10.0, 10.0, std::numbers::pi});
    CHECK(robotPose(west.get(), 0).theta == -std::numbers::pi);
    CHECK(space->satisfiesBounds(west.get()));
    // Synchronized interpolation: every robot at the same fraction, matching poseOnMotion.
    space->interpolate(a.get(), b.get(), 0.3, mid.get());
    for (std::size_t i = 0; i < s.robots.size(); ++i)
    {
        const Pose expected = poseOnMotion(s.robots[i].start, s.robots[i].goal, 0.3);
        const Pose got = robotPose(mid.get(), i);
        CHECK(got.x == Approx(expected.x));
        CHECK(got.y == Approx(expected.y));
        CHECK(std::abs(angleDifference(got.theta, expected.theta)) < 1e-9);
    }
}

TEST_CASE("ompl layer: validity checkers", "[ompl]")
{
    const Scenario s = resolveScenario("paper-9");
    auto map = std::make_shared<ObstacleMap>(s.map);
    auto si = makeCompositeSpaceInformation(s, map, fineStep);
    ob::ScopedState<> state(si);
    setCompositeStart(s, state.get());
    CHECK(si->isValid(state.get()));
    CHECK(si->getStateValidityChecker()->clearance(state.get()) > 0.0);
    setCompositeGoal(s, state.get());
    CHECK(si->isValid(state.get()));
    // Two robots on top of each other.
    setRobotPose(state.get(), 1, robotPose(state.get(), 0));
    CHECK_FALSE(si->isValid(state.get()));
    CHECK(si->getStateValidityChecker()->clearance(state.get()) == 0.0);
    // A robot in an obstacle.
    setCompositeGoal(s, state.get());
    setRobotPose(state.get(), 0, {10.0, 10.0, 0.0});
    CHECK_FALSE(si->isValid(state.get()));

    auto robotSi = makeRobotSpaceInformation(s, 0, map, fineStep);
    ob::ScopedState<ob::SE2StateSpace> one(robotSi);
    setPose(one.get(), s.robots[0].start);
    CHECK(robotSi->isValid(one.get()));
    CHECK(robotSi->getStateValidityChecker()->clearance(one.get()) ==
          Approx(map->clearance(s.robots[0].footprint(s.robots[0].start))));
    setPose(one.get(), {1.0, 27.0, 0.0}); // sticks out of the map
    CHECK_FALSE(robotSi->isValid(one.get()));
}

TEST_CASE("ompl layer: composite motion validator never misses a dense exact collision", "[ompl]")
{
    const Scenario s = crowdedScenario();
    auto map = std::make_shared<ObstacleMap>(s.map);
    auto si = makeCompositeSpaceInformation(s, map, fineStep);
    std::mt19937_64 rng(42);
    ob::ScopedState<> a(si), b(si), last(si);
    int denseCollisions = 0, conservativeRejects = 0, agreedFree = 0;
    const int trials = 3000;
    for (int trial = 0; trial < trials; ++trial)
    {
        std::vector<FootprintMotion> motions;
        for (std::size_t i = 0; i < s.robots.size(); ++i)
        {
            Pose from = randomPose(rng, 2.0, 18.0);
            Pose to = randomPose(rng, 2.0, 18.0);
            // Short motions, some waits: the lattice's edges are a few units long.
            const double scale = std::uniform_real_distribution<double>(0.0, 0.5)(rng);
            to = {from.x + scale * (to.x - from.x), from.y + scale * (to.y - from.y),
                  trial % 5 == 0 ? from.theta : to.theta};
            if (trial % 7 == 0 && i == 1)
                to = from; // waiting robot
            setRobotPose(a.get(), i, from);
            setRobotPose(b.get(), i, to);
            motions.push_back({from, to, s.robots[i].length, s.robots[i].width});
        }
        const bool dense = denseCollides(*map, motions);
        std::pair<ob::State *, double> lastValid{last.get(), -1.0};
        const bool valid = si->checkMotion(a.get(), b.get());
        const bool validWithLast = si->getMotionValidator()->checkMotion(a.get(), b.get(), lastValid);
        REQUIRE(valid == validWithLast);
        if (dense)
        {
            ++denseCollisions;
            CHECK_FALSE(valid);
        }
        else if (!valid)
            ++conservativeRejects;
        else
            ++agreedFree;
        if (!valid)
        {
            CHECK(lastValid.second >= 0.0);
            CHECK(lastValid.second < 1.0);
        }
    }
    INFO("dense collisions " << denseCollisions << ", conservative rejects " << conservativeRejects << ", agreed free "
                             << agreedFree);
    CHECK(denseCollisions > trials / 4); // the test exercises collisions
    CHECK(agreedFree > trials / 20);     // and free motions
    // Conservative rejects come from clearances below maxStep = 0.05 only: rare.
    CHECK(conservativeRejects < trials / 20);
    WARN("composite validator on " << trials << " random motions: " << denseCollisions
                                   << " dense collisions (all caught), " << conservativeRejects
                                   << " conservative rejects, " << agreedFree << " free");
}

TEST_CASE("ompl layer: robot motion validator never misses a dense exact collision", "[ompl]")
{
    const Scenario s = crowdedScenario();
    auto map = std::make_shared<ObstacleMap>(s.map);
    auto si = makeRobotSpaceInformation(s, 0, map, fineStep);
    std::mt19937_64 rng(7);
    ob::ScopedState<ob::SE2StateSpace> a(si), b(si);
    int collisions = 0;
    for (int trial = 0; trial < 3000; ++trial)
    {
        const Pose from = randomPose(rng, 0.0, 20.0);
        const Pose to = randomPose(rng, 0.0, 20.0);
        setPose(a.get(), from);
        setPose(b.get(), to);
        const bool dense = denseCollides(*map, {{from, to, 3.2, 0.8}});
        collisions += dense;
        if (dense)
            CHECK_FALSE(si->checkMotion(a.get(), b.get()));
        CHECK(si->checkMotion(a.get(), b.get()) == motionValidOnMap(*map, {from, to, 3.2, 0.8}, fineStep));
    }
    CHECK(collisions > 500);
}

TEST_CASE("ompl layer: grazing motions at clearance just above and below the step bound", "[ompl]")
{
    // Robot 1 slides past robot 0 (parked) with a lateral gap g: accepted whenever g exceeds the
    // bound maxStep, rejected whenever the footprints overlap (g < 0).
    for (double gap : {-0.01, -0.001, 0.0, 0.001, 0.02, 0.049, 0.051, 0.1, 0.5})
    {
        const FootprintMotion parked{{30.0, 30.0, 0.0}, {30.0, 30.0, 0.0}, 3.2, 0.8};
        const FootprintMotion passing{{20.0, 30.8 + gap, 0.0}, {40.0, 30.8 + gap, 0.0}, 3.2, 0.8};
        const bool collides = motionsMayCollide(parked, passing, fineStep);
        INFO("gap " << gap);
        if (gap > fineStep)
            CHECK_FALSE(collides);
        if (gap < 0.0)
            CHECK(collides);
    }
    const FootprintMotion parked{{30.0, 30.0, 0.0}, {30.0, 30.0, 0.0}, 3.2, 0.8};
    const FootprintMotion through{{20.0, 30.5, 0.0}, {40.0, 30.5, 0.0}, 3.2, 0.8};
    CHECK(motionsMayCollide(parked, through, fineStep));
}

TEST_CASE("ompl layer: RRT-Connect on the composite space of paper-1 finds a checked path", "[ompl]")
{
    const Scenario s = resolveScenario("paper-1");
    auto map = std::make_shared<ObstacleMap>(s.map);
    auto si = makeCompositeSpaceInformation(s, map, fineStep);
    ob::ScopedState<> start(si), goal(si);
    setCompositeStart(s, start.get());
    setCompositeGoal(s, goal.get());
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);
    auto planner = std::make_shared<ompl::geometric::RRTConnect>(si);
    planner->setProblemDefinition(pdef);
    REQUIRE(planner->ob::Planner::solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
    const auto &path = *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    REQUIRE(path.getStateCount() >= 2);
    for (std::size_t k = 0; k + 1 < path.getStateCount(); ++k)
    {
        std::vector<FootprintMotion> motions;
        for (std::size_t i = 0; i < s.robots.size(); ++i)
            motions.push_back({robotPose(path.getState(k), i), robotPose(path.getState(k + 1), i), 3.2, 0.8});
        CHECK_FALSE(denseCollides(*map, motions));
    }
}
