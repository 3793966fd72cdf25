// CommonRoad import: hand-made small files for the edge cases, and the two files of
// /work/shared/commonroad (read in place, skipped with a message when absent).

#include "junction/planners/scenario/CommonRoad.h"
#include "junction/planners/scenario/ObstacleMap.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

using namespace junction::planners;
using Catch::Matchers::Contains;

namespace
{
    struct Lane
    {
        std::string id;
        std::vector<Vec2> left, right;
        std::vector<std::string> successors, predecessors;
    };

    std::string points(const std::vector<Vec2> &ps)
    {
        std::ostringstream out;
        for (const Vec2 &p : ps)
            out << "<point><x>" << p.x << "</x><y>" << p.y << "</y></point>";
        return out.str();
    }

    /** A straight lane from a to b, 3.5 wide; left is left of the driving direction unless flipped. */
    Lane straight(const std::string &id, Vec2 a, Vec2 b, bool leftHanded = false)
    {
        const double dx = b.x - a.x, dy = b.y - a.y, n = std::hypot(dx, dy);
        const Vec2 off{-dy / n * 1.75, dx / n * 1.75};
        Lane l{id, {}, {}, {}, {}};
        for (int k = 0; k <= 4; ++k)
        {
            const Vec2 c{a.x + dx * k / 4.0, a.y + dy * k / 4.0};
            l.left.push_back({c.x + off.x, c.y + off.y});
            l.right.push_back({c.x - off.x, c.y - off.y});
        }
        if (leftHanded)
            std::swap(l.left, l.right);
        return l;
    }

    /** West lane 1 -> straight 2 -> outgoing 3 (east); south lane 4 -> right turn 5 -> 3. */
    std::vector<Lane> junctionLanes(bool leftHanded = false)
    {
        std::vector<Lane> lanes{straight("1", {0, 0}, {40, 0}, leftHanded), straight("2", {40, 0}, {50, 0}),
                                straight("3", {50, 0}, {90, 0}), straight("4", {45, -45}, {45, -5}),
                                straight("5", {45, -5}, {50, 0})};
        lanes[0].successors = {"2"};
        lanes[1].successors = {"3"};
        lanes[1].predecessors = {"1"};
        lanes[2].predecessors = {"2", "5"};
        lanes[3].successors = {"5"};
        lanes[4].successors = {"3"};
        return lanes;
    }

    const std::string kIntersection = R"(<intersection id="100">
  <incoming id="101"><incomingLanelet ref="1"/><successorsStraight ref="2"/></incoming>
  <incoming id="102"><incomingLanelet ref="4"/><successorsRight ref="5"/></incoming>
</intersection>)";

    std::string file(const std::string &name, const std::vector<Lane> &lanes, const std::string &intersection,
                     const std::string &version = "2020a")
    {
        const std::filesystem::path dir = std::filesystem::path(JUNCTION_BINARY_DIR) / "test-commonroad";
        std::filesystem::create_directories(dir);
        std::ofstream out(dir / name);
        out << "<?xml version='1.0' encoding='UTF-8'?>\n<commonRoad commonRoadVersion=\"" << version
            << "\" timeStepSize=\"0.1\" benchmarkID=\"TEST\">\n";
        for (const Lane &l : lanes)
        {
            out << "<lanelet id=\"" << l.id << "\"><leftBound>" << points(l.left) << "</leftBound><rightBound>"
                << points(l.right) << "</rightBound>";
            for (const auto &p : l.predecessors)
                out << "<predecessor ref=\"" << p << "\"/>";
            for (const auto &s : l.successors)
                out << "<successor ref=\"" << s << "\"/>";
            out << "</lanelet>\n";
        }
        out << intersection << "\n</commonRoad>\n";
        return (dir / name).string();
    }

    std::string errorOf(const std::string &path, const CommonRoadImport &options = {})
    {
        try
        {
            importCommonRoad(path, options);
        }
        catch (const ScenarioError &e)
        {
            return e.what();
        }
        FAIL("no ScenarioError for " << path);
        return "";
    }

    /** Every start and goal is inside the map, off the obstacles: the loader's own checks passed. */
    void checkPlaced(const Scenario &s, std::size_t robots)
    {
        REQUIRE(s.robots.size() == robots);
        const ObstacleMap map(s.map);
        for (const RobotSpec &r : s.robots)
        {
            CHECK(map.isValid(r.footprint(r.start)));
            CHECK(map.isValid(r.footprint(r.goal)));
            CHECK(r.reference.size() >= 2);
        }
    }
} // namespace

TEST_CASE("commonroad: a small junction imports, deterministic by seed", "[commonroad]")
{
    const std::string path = file("small.xml", junctionLanes(), kIntersection);
    CommonRoadImport options;
    options.robots = 4;
    const Scenario a = importCommonRoad(path, options);
    checkPlaced(a, 4);
    CHECK(a.name == "small-4");
    CHECK_THAT(a.description, Contains("intersection 100"));
    CHECK_FALSE(a.map.obstacles.empty());
    const Scenario b = importCommonRoad(path, options);
    for (std::size_t i = 0; i < a.robots.size(); ++i)
        CHECK(a.robots[i].start.x == b.robots[i].start.x);
    // Only right turns: the robots all come from lane 4.
    options.movements = {"right"};
    options.robots = 2;
    const Scenario right = importCommonRoad(path, options);
    checkPlaced(right, 2);
    for (const RobotSpec &r : right.robots)
        CHECK_THAT(r.id, Contains("right"));
    // The name-or-path form: FILE.xml?robots=N&seed=S&movements=a+b.
    CHECK(resolveScenario(path + "?robots=3&seed=2&movements=straight+right").robots.size() == 3);
    CHECK(resolveScenario(path).robots.size() == 4);
    CHECK_THROWS_WITH(resolveScenario(path + "?robot=3"), Contains("unknown import option 'robot'"));
}

TEST_CASE("commonroad: edge cases - left-handed bounds, no successors, format 2018a", "[commonroad]")
{
    // Bounds given the other way round still make the same lane.
    checkPlaced(importCommonRoad(file("lefthanded.xml", junctionLanes(true), kIntersection), {}), 4);
    // A connecting lanelet without successors: the goal lies on it.
    auto lanes = junctionLanes();
    lanes[1] = straight("2", {40, 0}, {70, 0});
    lanes[1].predecessors = {"1"};
    CommonRoadImport one;
    one.robots = 1;
    one.movements = {"straight"};
    const Scenario dead = importCommonRoad(file("deadend.xml", lanes, kIntersection), one);
    checkPlaced(dead, 1);
    CHECK(dead.robots[0].goal.x > dead.robots[0].start.x + 20);
    // A 2018a file (no intersection elements) and a 2020a file without one are refused, saying why.
    CHECK_THAT(errorOf(file("old.xml", junctionLanes(), "", "2018a")),
               Contains("old.xml: commonRoad: no <intersection> element") && Contains("2018a"));
    // The 2018a header with an intersection element is read like 2020a.
    checkPlaced(importCommonRoad(file("old-with.xml", junctionLanes(), kIntersection, "2018a"), {}), 4);
}

TEST_CASE("commonroad: bad files get one-line errors naming file, element and why", "[commonroad]")
{
    auto lanes = junctionLanes();
    lanes[0].right.pop_back();
    CHECK_THAT(errorOf(file("uneven.xml", lanes, kIntersection)),
               Contains("uneven.xml: lanelet 1: leftBound has 5 points, rightBound 4"));
    const std::string dangling = R"(<intersection id="9"><incoming id="1"><incomingLanelet ref="77"/>
      <successorsLeft ref="2"/></incoming></intersection>)";
    CHECK_THAT(errorOf(file("dangling.xml", junctionLanes(), dangling)),
               Contains("incomingLanelet: refers to lanelet 77, which the file does not have"));
    CHECK_THAT(errorOf(file("empty.xml", {}, "")), Contains("empty.xml: commonRoad: no <lanelet> elements"));
    const std::string broken = std::string(JUNCTION_BINARY_DIR) + "/test-commonroad/broken.xml";
    std::ofstream(broken) << "<commonRoad><lanelet id=\"1\">";
    CHECK_THAT(errorOf(broken), Contains("broken.xml: document: not readable XML"));
    CommonRoadImport many;
    many.robots = 40;
    CHECK_THAT(errorOf(file("small.xml", junctionLanes(), kIntersection), many),
               Contains("intersection 100: room for") && Contains("40 asked for"));
    // Absurd counts end as fast: placing stops after a round that places no robot (it looped 2^64 rounds).
    many.robots = std::numeric_limits<std::size_t>::max();
    CHECK_THAT(errorOf(file("small.xml", junctionLanes(), kIntersection), many), Contains("room for"));
    // Routes over more than 10 million map cells are refused before the cells are made (bad_alloc).
    auto far = junctionLanes();
    far[1] = straight("2", {40, 0}, {9e12, 0});
    far[1].predecessors = {"1"};
    far[1].successors = {"3"};
    CHECK_THAT(errorOf(file("far.xml", far, kIntersection)),
               Contains("far.xml: import: the routes of intersection 100 span") && Contains("more than 1e+07 cells"));
    CommonRoadImport odd;
    odd.movements = {"u-turn"};
    CHECK_THAT(errorOf(file("small.xml", junctionLanes(), kIntersection), odd), Contains("unknown movement 'u-turn'"));
    for (const std::string &message : {errorOf(file("uneven.xml", lanes, kIntersection)), errorOf(broken)})
        CHECK(message.find('\n') == std::string::npos);
}

TEST_CASE("commonroad: the shared files import at 2 to 10 robots in under a second", "[commonroad]")
{
    const std::string dir = "/work/shared/commonroad";
    for (const char *name : {"ZAM_Intersection-1_1_T-1.xml", "BEL_Putte-3_1_T-1.xml"})
    {
        const std::string path = dir + "/" + name;
        if (!std::filesystem::exists(path))
        {
            WARN("skipped: " << path << " is absent");
            continue;
        }
        for (std::size_t robots : {2u, 4u, 6u, 8u, 10u})
        {
            INFO(name << " with " << robots << " robots");
            CommonRoadImport options;
            options.robots = robots;
            const auto started = std::chrono::steady_clock::now();
            const Scenario s = importCommonRoad(path, options);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            checkPlaced(s, robots);
            CHECK(seconds < 1.0);
            std::set<std::string> ids;
            for (const RobotSpec &r : s.robots)
                ids.insert(r.id);
            CHECK(ids.size() == robots);
        }
    }
}
