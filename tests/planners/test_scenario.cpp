// Scenario loader: error messages name file, line and field; semantic checks; angle
// normalization; JSON round trip; computed references are deterministic.

#include "QuietOmpl.h"
#include "junction/framework/AtomicFile.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/planners/scenario/ObstacleMap.h"
#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/ScenarioJson.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

using namespace junction::planners;
using Catch::Matchers::Contains;

namespace
{

    /** A valid two-robot scenario on a 60 map with one block; tests break one thing at a time. */
    const std::string base = R"(name: small
description: two robots
map:
  size: 60
  obstacles:
    - [[0, 0], [24, 0], [24, 24], [0, 24]]
robots:
  - id: r1
    start: [2, 27, 0]
    goal: [58, 27, 0]
    reference: [[2, 27], [58, 27]]
  - id: r2
    start: [33, 2, 1.5707963]
    goal: [33, 58, 1.5707963]
)";

    std::string replace(std::string text, const std::string &from, const std::string &to)
    {
        const auto at = text.find(from);
        REQUIRE(at != std::string::npos);
        return text.replace(at, from.size(), to);
    }

    /** The message of the ScenarioError that parsing throws (fails the test when none is thrown). */
    std::string errorOf(const std::string &text)
    {
        try
        {
            parseScenario(text, "test.yaml", referencePlanner());
        }
        catch (const ScenarioError &e)
        {
            return e.what();
        }
        FAIL("no ScenarioError for:\n" << text);
        return "";
    }
} // namespace

TEST_CASE("scenario: a valid file loads with defaults filled in", "[scenario]")
{
    const Scenario s = parseScenario(base, "test.yaml", referencePlanner());
    CHECK(s.name == "small");
    CHECK(s.source == "test.yaml");
    CHECK(s.map.width == 60.0);
    CHECK(s.map.height == 60.0);
    REQUIRE(s.robots.size() == 2);
    CHECK(s.robots[0].length == 3.2);
    CHECK(s.robots[0].width == 0.8);
    CHECK(s.robots[0].maxSpeed == 1.0);
    CHECK_FALSE(s.robots[0].referenceComputed);
    CHECK(s.robots[1].referenceComputed); // r2 has none: planned
    REQUIRE(s.robots[1].reference.size() >= 2);
    CHECK(s.robots[1].reference.front().x == 33.0);
    CHECK(s.robots[1].reference.back().y == 58.0);
}

TEST_CASE("scenario: syntax and type errors name file, line and field", "[scenario]")
{
    CHECK_THAT(errorOf("name: x\nmap: {size: 60\nrobots: []\n"), Contains("test.yaml:") && Contains("not valid YAML"));
    CHECK_THAT(errorOf("- just a list\n"), Contains("test.yaml:1:") && Contains("top level"));

    // Wrong type: a string where a number goes; r1's start is on line 9.
    CHECK_THAT(errorOf(replace(base, "start: [2, 27, 0]", "start: [2, abc, 0]")),
               Contains("test.yaml:9:") && Contains("field 'robots[0].start[1]'") && Contains("'abc'"));
    CHECK_THAT(errorOf(replace(base, "start: [2, 27, 0]", "start: [2, 27]")),
               Contains("test.yaml:9:") && Contains("field 'robots[0].start'") && Contains("[x, y, theta]"));
    CHECK_THAT(errorOf(replace(base, "size: 60", "size: -5")),
               Contains("test.yaml:4:") && Contains("field 'map.size'") && Contains("positive"));
    CHECK_THAT(errorOf(replace(base, "size: 60", "size: [60, 40, 1]")), Contains("field 'map.size'"));
    CHECK_THAT(errorOf(replace(base, "robots:\n", "robot_defaults: {length: zero}\nrobots:\n")),
               Contains("field 'robot_defaults.length'"));
}

TEST_CASE("scenario: missing fields are reported at their parent", "[scenario]")
{
    CHECK_THAT(errorOf(replace(base, "    goal: [58, 27, 0]\n", "")),
               Contains("test.yaml:8:") && Contains("field 'robots[0].goal'") && Contains("missing"));
    CHECK_THAT(errorOf(replace(base, "  - id: r2\n", "  - name: r2\n")), Contains("field 'robots[1].id'"));
    CHECK_THAT(errorOf(replace(base, "  size: 60\n", "")), Contains("field 'map.size'") && Contains("missing"));
    CHECK_THAT(errorOf("name: x\nmap: {size: 10}\n"), Contains("field 'robots'") && Contains("missing"));
}

TEST_CASE("scenario: semantic errors", "[scenario]")
{
    SECTION("pose outside the map")
    {
        CHECK_THAT(errorOf(replace(base, "start: [33, 2, 1.5707963]", "start: [33, 1, 1.5707963]")),
                   Contains("test.yaml:13:") && Contains("robots[1].start") && Contains("leaves the map"));
        CHECK_THAT(errorOf(replace(base, "goal: [33, 58, 1.5707963]", "goal: [33, 59, 1.5707963]")),
                   Contains("test.yaml:14:") && Contains("robots[1].goal") && Contains("leaves the map"));
    }
    SECTION("pose overlapping an obstacle")
    {
        CHECK_THAT(errorOf(replace(base, "start: [33, 2, 1.5707963]", "start: [24.3, 10, 1.5707963]")),
                   Contains("test.yaml:13:") && Contains("robots[1].start") &&
                       Contains("overlaps obstacle map.obstacles[0]"));
    }
    SECTION("starts or goals overlapping each other")
    {
        std::string text = replace(base, "start: [33, 2, 1.5707963]", "start: [3, 27.5, 0]");
        CHECK_THAT(errorOf(text), Contains("robots[1].start") && Contains("overlaps the start of robot 'r1'"));
        text = replace(base, "goal: [33, 58, 1.5707963]", "goal: [57, 27, 0.1]");
        CHECK_THAT(errorOf(text), Contains("robots[1].goal") && Contains("overlaps the goal of robot 'r1'"));
    }
    SECTION("duplicate ids")
    {
        CHECK_THAT(errorOf(replace(base, "id: r2", "id: r1")),
                   Contains("test.yaml:12:") && Contains("robots[1].id") && Contains("duplicate robot id 'r1'"));
    }
    SECTION("degenerate references")
    {
        CHECK_THAT(errorOf(replace(base, "reference: [[2, 27], [58, 27]]", "reference: [[2, 27]]")),
                   Contains("test.yaml:11:") && Contains("robots[0].reference") && Contains("at least 2 points"));
        CHECK_THAT(errorOf(replace(base, "reference: [[2, 27], [58, 27]]", "reference: [[2, 27], [2, 27]]")),
                   Contains("robots[0].reference") && Contains("zero length"));
        CHECK_THAT(errorOf(replace(base, "reference: [[2, 27], [58, 27]]", "reference: [[3, 27], [58, 27]]")),
                   Contains("robots[0].reference[0]") && Contains("not at the start"));
        CHECK_THAT(errorOf(replace(base, "reference: [[2, 27], [58, 27]]", "reference: [[2, 27], [50, 27]]")),
                   Contains("robots[0].reference[1]") && Contains("not at the goal"));
    }
    SECTION("obstacles: not convex, degenerate, repeated vertices")
    {
        const std::string block = "[[0, 0], [24, 0], [24, 24], [0, 24]]";
        CHECK_THAT(errorOf(replace(base, block, "[[0, 0], [24, 0], [6, 6], [0, 24]]")),
                   Contains("test.yaml:6:") && Contains("map.obstacles[0]") && Contains("not convex"));
        CHECK_THAT(errorOf(replace(base, block, "[[0, 0], [10, 0], [20, 0]]")), Contains("zero area"));
        CHECK_THAT(errorOf(replace(base, block, "[[0, 0], [24, 0], [24, 0], [0, 24]]")), Contains("repeated vertex"));
        CHECK_THAT(errorOf(replace(base, block, "[[0, 0], [24, 0]]")), Contains("at least 3 vertices"));
        // A pentagram turns the same way at every vertex but winds twice.
        CHECK_THAT(errorOf(replace(base, block, "[[10, 0], [16, 19], [0, 7], [20, 7], [4, 19]]")),
                   Contains("self-intersecting"));
    }
}

TEST_CASE("scenario: clockwise obstacles are reordered, closed rings accepted", "[scenario]")
{
    const Scenario s = parseScenario(
        replace(base, "[[0, 0], [24, 0], [24, 24], [0, 24]]", "[[0, 0], [0, 24], [24, 24], [24, 0], [0, 0]]"),
        "test.yaml", referencePlanner());
    REQUIRE(s.map.obstacles.size() == 1);
    const Polygon &p = s.map.obstacles[0];
    REQUIRE(p.size() == 4);
    double area2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        area2 += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
    CHECK(area2 == Approx(2.0 * 24.0 * 24.0));
}

TEST_CASE("scenario: angles within a turn are normalized, not rejected", "[scenario]")
{
    std::string text = replace(base, "start: [2, 27, 0]", "start: [2, 27, 6.283185307]");
    text = replace(text, "goal: [58, 27, 0]", "goal: [58, 27, -6.283185307]");
    text = replace(text, "start: [33, 2, 1.5707963]", "start: [33, 2, -4.712388980]");
    const Scenario s = parseScenario(text, "test.yaml", referencePlanner());
    CHECK(std::abs(s.robots[0].start.theta) < 1e-6);
    CHECK(std::abs(s.robots[0].goal.theta) < 1e-6);
    CHECK(s.robots[1].start.theta > -std::numbers::pi);
    CHECK(s.robots[1].start.theta <= std::numbers::pi);
    CHECK(std::abs(s.robots[1].start.theta - std::numbers::pi / 2.0) < 1e-6);
}

TEST_CASE("scenario: strict keys, with 'did you mean' and file:line:field", "[scenario]")
{
    CHECK_THAT(errorOf(replace(base, "  - id: r1\n", "  - id: r1\n    lenght: 5\n")),
               Contains("test.yaml:9:5: field 'robots[0].lenght': unknown key 'lenght'; did you mean 'length'?"));
    CHECK_THAT(errorOf(replace(base, "map:\n", "mapp: 1\nmap:\n")),
               Contains("field 'mapp': unknown key 'mapp'; did you mean 'map'?"));
    CHECK_THAT(errorOf(replace(base, "  size: 60\n", "  size: 60\n  obstacle: []\n")),
               Contains("field 'map.obstacle'") && Contains("did you mean 'obstacles'?"));
    CHECK_THAT(errorOf(base + "robot_defaults: {length: 3, maxspeed: 2}\n"),
               Contains("field 'robot_defaults.maxspeed'") && Contains("did you mean 'max_speed'?"));
    CHECK_THAT(errorOf(base + "colour: red\n"),
               Contains("unknown key 'colour'; expected one of name, description, units"));
    CHECK_THAT(errorOf(base + "units: {angle: grad}\n"), Contains("field 'units.angle': expected rad or deg"));
}

TEST_CASE("scenario: headings in degrees by habit are refused, units: {angle: deg} accepts them", "[scenario]")
{
    // 180 "degrees" read as radians would silently become -2.21 rad.
    const std::string degrees = replace(base, "start: [33, 2, 1.5707963]", "start: [33, 2, 90]");
    CHECK_THAT(errorOf(degrees), Contains("test.yaml:13:20: field 'robots[1].start[2]': heading 90 is more than one "
                                          "turn in radians; for 90 degrees write 1.5708 or set units: {angle: deg}"));
    std::string inDegrees = replace(base, "start: [33, 2, 1.5707963]", "start: [33, 2, 90]");
    inDegrees = replace(inDegrees, "goal: [33, 58, 1.5707963]", "goal: [33, 58, 90]");
    const Scenario s = parseScenario("units: {angle: deg}\n" + inDegrees, "test.yaml", referencePlanner());
    CHECK(s.robots[1].start.theta == Approx(std::numbers::pi / 2.0));
    CHECK(s.robots[0].start.theta == 0.0);

    // A heading within a turn that contradicts the given reference (180 degrees off it).
    const std::string backwards = replace(base, "start: [2, 27, 0]", "start: [2, 27, 3.14159]");
    CHECK_THAT(errorOf(backwards), Contains("field 'robots[0].start': robot 'r1' start heading 3.14159 is 180 "
                                            "degrees off the direction of its reference where it starts (0 rad)") &&
                                       Contains("or set units: {angle: deg}"));
    const std::string goalOff = replace(base, "goal: [58, 27, 0]", "goal: [58, 27, 2]");
    CHECK_THAT(errorOf(goalOff), Contains("field 'robots[0].goal'") && Contains("where it ends"));
    // Within 90 degrees of the reference is fine.
    CHECK_NOTHROW(
        parseScenario(replace(base, "start: [2, 27, 0]", "start: [2, 27, 1.5]"), "test.yaml", referencePlanner()));
}

TEST_CASE("scenario: size [W, H], per-robot overrides, planner section", "[scenario]")
{
    std::string text = replace(base, "size: 60", "size: [60, 40]");
    text = replace(text, "goal: [33, 58, 1.5707963]", "goal: [33, 38, 1.5707963]\n    length: 2\n    max_speed: 2.5");
    text += "robot_defaults: {width: 1.0}\nplanner: {iterations: 500, mode: fast}\n";
    const Scenario s = parseScenario(text, "test.yaml", referencePlanner());
    CHECK(s.map.height == 40.0);
    CHECK(s.robots[0].width == 1.0);
    CHECK(s.robots[1].length == 2.0);
    CHECK(s.robots[1].maxSpeed == 2.5);
    CHECK(s.planner.at("iterations") == "500");
    CHECK(s.planner.at("mode") == "fast");
}

TEST_CASE("scenario: JSON is accepted and the JSON writer round-trips", "[scenario]")
{
    const Scenario a =
        parseScenario(base + "planner: {iterations: 500, greedy: true, mode: fast}\n", "test.yaml", referencePlanner());
    const nlohmann::json j = scenarioToJson(a);
    CHECK(j["map"]["size"] == nlohmann::json::array({60.0, 60.0}));
    CHECK(j["robots"][0]["length"] == 3.2);
    CHECK(j["planner"]["iterations"] == 500);
    CHECK(j["planner"]["greedy"] == true);
    const Scenario b = parseScenario(j.dump(2), "test.json", referencePlanner());
    CHECK(scenarioToJson(b) == j);
    CHECK(b.robots[1].referenceComputed);
}

TEST_CASE("scenario: files, built-in names and the JUNCTION_SCENARIO_PATH list", "[scenario]")
{
    const std::filesystem::path dir = std::filesystem::path(JUNCTION_BINARY_DIR) / "test-scenario-dir";
    const std::filesystem::path other = std::filesystem::path(JUNCTION_BINARY_DIR) / "test-scenario-dir-2";
    std::filesystem::create_directories(dir);
    std::filesystem::create_directories(other);
    junction::writeFileAtomically((dir / "mine.yaml").string(), base);
    junction::writeFileAtomically((other / "theirs.yaml").string(), replace(base, "name: small", "name: theirs"));
    junction::writeFileAtomically((other / "mine.yaml").string(), replace(base, "name: small", "name: hidden"));
    CHECK(loadScenario((dir / "mine.yaml").string()).name == "small");
    CHECK(resolveScenario((dir / "mine.yaml").string()).robots.size() == 2);
    CHECK_THROWS_WITH(loadScenario((dir / "absent.yaml").string()), Contains("absent.yaml") && Contains("cannot read"));
    CHECK_THROWS_WITH(resolveScenario("no-such-scenario"), Contains("paper-1"));
    CHECK_THROWS_WITH(resolveScenario("paper-11"), Contains("did you mean 'paper-1'?"));

    // A ':'-separated list adds to the built-ins; an earlier folder's name hides a later one's.
    ::setenv("JUNCTION_SCENARIO_PATH", (dir.string() + "::" + other.string()).c_str(), 1);
    CHECK(scenarioSearchPath() == std::vector<std::string>{dir.string(), other.string(), scenarioDirectory()});
    const auto names = builtinScenarioNames();
    REQUIRE(names.size() >= 3);
    CHECK(names[0] == "mine");
    CHECK(names[1] == "theirs");
    CHECK(std::find(names.begin(), names.end(), "paper-1") != names.end());
    CHECK(std::count(names.begin(), names.end(), "mine") == 1);
    CHECK(resolveScenario("mine").name == "small");
    CHECK(resolveScenario("theirs").name == "theirs");
    CHECK(resolveScenario("paper-1").robots.size() == 2);
    ::unsetenv("JUNCTION_SCENARIO_PATH");
    CHECK(builtinScenarioNames().front() == "paper-1");
}

TEST_CASE("scenario: computed references are deterministic and independent of OMPL's global RNG", "[scenario]")
{
    const Scenario a = parseScenario(base, "test.yaml", referencePlanner());
    // Consume seeds from OMPL's process-wide seed sequence: a planner seeded from it would change.
    for (int i = 0; i < 5; ++i)
    {
        ompl::RNG rng;
        rng.uniform01();
    }
    const Scenario b = parseScenario(base, "test.yaml", referencePlanner());
    REQUIRE(a.robots[1].reference.size() == b.robots[1].reference.size());
    for (std::size_t i = 0; i < a.robots[1].reference.size(); ++i)
    {
        CHECK(a.robots[1].reference[i].x == b.robots[1].reference[i].x);
        CHECK(a.robots[1].reference[i].y == b.robots[1].reference[i].y);
    }
    // A different seed in the planner section is honoured (and still valid).
    const Scenario c = parseScenario(base + "planner: {reference_seed: 7}\n", "test.yaml", referencePlanner());
    CHECK(c.robots[1].reference.size() >= 2);
    CHECK_THAT(errorOf(base + "planner: {reference_iterations: lots}\n"), Contains("planner.reference_iterations"));
}

TEST_CASE("scenario: without a reference source a robot without reference keeps none", "[scenario]")
{
    const Scenario s = parseScenario(base, "test.yaml");
    CHECK(s.robots[0].reference.size() >= 2);
    CHECK(s.robots[1].reference.empty());
    CHECK_FALSE(s.robots[1].referenceComputed);
}
