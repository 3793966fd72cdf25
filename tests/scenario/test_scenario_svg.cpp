// The SVG helper: coordinates (y up), escaping, one shape per robot start and goal.

#include "junction/framework/Colour.h"
#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Svg.h"

#include <catch2/catch.hpp>
#include <regex>
#include <set>

using namespace junction::planners;
using junction::contrastRatio;
using junction::legibleOn;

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
    // References, plus one heading marker per footprint, plus the axes' frame.
    CHECK(count(svg, "<polyline") == s.robots.size() * 3 + 1);
    for (std::size_t i = 0; i < s.robots.size(); ++i)
        CHECK(svg.find(">" + s.robots[i].id + "</text>") != std::string::npos);
    CHECK(svg.find(robotColour(0)) != std::string::npos);
    CHECK(robotColour(0) != robotColour(1));
}

TEST_CASE("svg: 100 robots get 100 colours, the generated ones legible on white", "[svg]")
{
    std::set<std::string> colours;
    for (std::size_t i = 0; i < 100; ++i)
    {
        colours.insert(robotColour(i));
        if (i >= 12)
            CHECK(contrastRatio(robotColour(i), "#ffffff") >= 4.5);
        // Ids are drawn darkened where needed: legible on the map.
        CHECK(contrastRatio(legibleOn(robotColour(i), kMapBackground), kMapBackground) >= 4.5);
    }
    CHECK(colours.size() == 100);
}

TEST_CASE("svg: a scenario picture is cropped to the robots' region, with axes and a legend", "[svg]")
{
    Scenario wide = resolveScenario("paper-5");
    wide.map.width *= 3.0; // room the robots do not use is left out of the picture
    const SvgWindow region = usedRegion(wide);
    CHECK(region.upper.x < 0.4 * wide.map.width);
    const std::string cropped = drawScenario(wide).str();
    CHECK(cropped.find("viewBox=\"34 ") != std::string::npos); // the nested, clipped window
    const Scenario s = resolveScenario("grid-2x2-16");
    const std::string svg = drawScenario(s).str();
    CHECK(svg.find(">metres</text>") != std::string::npos);
    for (const RobotSpec &r : s.robots) // each id beside its start and in the legend
        CHECK(count(svg, ">" + r.id + "</text>") == 2);
}
