// The SVG helper: coordinates (y up), escaping, one shape per robot start and goal.

#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Svg.h"

#include <catch2/catch.hpp>
#include <regex>

using namespace junction::planners;

namespace
{
    std::size_t count(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
            ++n;
        return n;
    }
} // namespace

TEST_CASE("svg: world coordinates map to pixels with y up", "[svg]")
{
    SvgCanvas canvas(10.0, 5.0, 10.0, 2.0, 0.0);
    canvas.polyline({{0.0, 0.0}, {10.0, 5.0}}, {});
    const std::string svg = canvas.str();
    CHECK(svg.find("width=\"104\" height=\"54\"") != std::string::npos);
    CHECK(svg.find("points=\"2,52 102,2\"") != std::string::npos);
}

TEST_CASE("svg: text is escaped", "[svg]")
{
    SvgCanvas canvas(1.0, 1.0, 10.0);
    canvas.text({0.5, 0.5}, "a<b & \"c\"", 10.0);
    const std::string svg = canvas.str();
    CHECK(svg.find("a&lt;b &amp; &quot;c&quot;") != std::string::npos);
    CHECK(svg.find("a<b") == std::string::npos);
}

TEST_CASE("svg: a scenario picture has the map, every obstacle, start, goal and reference", "[svg]")
{
    const Scenario s = resolveScenario("paper-5");
    const std::string svg = drawScenario(s).str();
    // Map background + obstacles + one footprint for each start and goal.
    CHECK(count(svg, "<polygon") == 1 + s.map.obstacles.size() + 2 * s.robots.size());
    // References, plus one heading marker per footprint.
    CHECK(count(svg, "<polyline") == s.robots.size() * 3);
    for (std::size_t i = 0; i < s.robots.size(); ++i)
        CHECK(svg.find(">" + s.robots[i].id + "</text>") != std::string::npos);
    CHECK(svg.find(robotColour(0)) != std::string::npos);
    CHECK(robotColour(0) != robotColour(1));
    CHECK(robotColour(0) == robotColour(12));
}
