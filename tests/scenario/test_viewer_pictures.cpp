// The viewer page (Viewer.h) and the labelled pictures of a solution (SolutionPictures.h): the data
// is embedded and cannot end its script element, the page fetches nothing, and the pictures carry
// ids, a legend, axes and a crop. The drawing itself is checked in a browser (tests/viewer).

#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Solution.h"
#include "junction/planners/scenario/SolutionPictures.h"
#include "junction/planners/scenario/Svg.h"
#include "junction/planners/scenario/Viewer.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace junction::planners;

namespace
{
    /** Two robots passing on a 60 x 40 map, used only in [10, 50] x [10, 30]: straight trajectories. */
    Solution passing()
    {
        Solution s;
        s.scenario = parseScenario(R"(
name: passing</script>
map: {size: [60, 40]}
robots:
  - {id: "a<b", start: [15, 15, 0], goal: [45, 15, 0], reference: [[15, 15], [45, 15]]}
  - {id: r2, start: [45, 25, 3.141592653589793], goal: [15, 25, 3.141592653589793], reference: [[45, 25], [15, 25]]}
)",
                                   "passing.yaml");
        for (const RobotSpec &r : s.scenario.robots)
        {
            RobotTrajectory t;
            t.id = r.id;
            t.waypoints = {{0.0, r.start}, {5.0, r.start}, {35.0, r.goal}};
            s.robots.push_back(t);
        }
        s.feasible = true;
        s.cost = 60.0;
        s.metrics = {{"flowtime", 70.0}};
        return s;
    }
} // namespace

TEST_CASE("viewer: the page embeds the plans as data that cannot end its script", "[viewer]")
{
    const Solution s = passing();
    const std::string page = viewerPage({{"one", s, nullptr}, {"two", s, nullptr}}, "Junction: passing");
    CHECK(page.find("@JUNCTION_DATA@") == std::string::npos);
    CHECK(page.find("window.junctionViewer") != std::string::npos);
    const auto begin = page.find("<script id=\"junction-data\" type=\"application/json\">");
    REQUIRE(begin != std::string::npos);
    const auto end = page.find("</script>", begin);
    const std::string data = page.substr(begin, end - begin);
    CHECK(data.find("passing<\\/script>") != std::string::npos); // the name, escaped, not the end
    const auto json = nlohmann::json::parse(data.substr(data.find('>') + 1));
    REQUIRE(json["plans"].size() == 2);
    CHECK(json["plans"][0]["robots"][0]["waypoints"][2][0] == 35.0);
    CHECK(json["plans"][0]["measures"]["sum of lengths"] == 60.0);
    CHECK(json["plans"][0]["measures"]["makespan"] == 35.0);
    CHECK(json["plans"][0]["measures"]["flowtime"] == 70.0);
    CHECK(json["plans"][0]["measures"]["valid"] == "yes");
    // Nothing to fetch: no external script, style, font or image.
    CHECK(page.find("src=") == std::string::npos);
    CHECK(page.find("href=") == std::string::npos);
    CHECK(page.find("@import") == std::string::npos);
    CHECK_THROWS(viewerPage({}, "none"));
}

TEST_CASE("pictures: trajectories and snapshots have ids, a legend, axes and a crop", "[svg]")
{
    const Solution s = passing();
    const std::string trajectories = trajectoryPicture(s.scenario, s.robots, "passing");
    for (const char *id : {">a&lt;b</text>", ">r2</text>"})
        CHECK(trajectories.find(id) != std::string::npos);
    CHECK(trajectories.find(">metres</text>") != std::string::npos);
    CHECK(trajectories.find("dots every 5 s") != std::string::npos); // time ticks: makespan 35 -> step 5
    CHECK(trajectories.find("overflow=\"hidden\"") != std::string::npos);
    // Cropped to [15 - 1.65 - 3, 45 + 1.65 + 3] x [10.35, 29.65]: ticks 5 m apart from 15 to 45, no 0 or 60.
    CHECK(trajectories.find(">15</text>") != std::string::npos);
    CHECK(trajectories.find(">45</text>") != std::string::npos);
    CHECK(trajectories.find(">0</text>") == std::string::npos);
    CHECK(trajectories.find(">60</text>") == std::string::npos);

    const std::string snapshots = snapshotPicture(s.scenario, s.robots, 4, 2);
    CHECK(snapshots.find("end, t = 35.0 s of 35") != std::string::npos);
    std::size_t ids = 0;
    for (auto at = snapshots.find(">r2</text>"); at != std::string::npos; at = snapshots.find(">r2</text>", at + 1))
        ++ids;
    CHECK(ids == 4); // the id on every panel
}

TEST_CASE("pictures: the used region grows by the footprint and the margin, within the map", "[svg]")
{
    const Solution s = passing();
    const SvgWindow w = usedRegion(s.scenario, {}, 3.0);
    const double reach = 0.5 * std::hypot(3.2, 0.8);
    CHECK(w.lower.x == Approx(15.0 - reach - 3.0));
    CHECK(w.upper.y == Approx(25.0 + reach + 3.0));
    const SvgWindow all = usedRegion(s.scenario, {}, 100.0);
    CHECK(all.lower.x == 0.0);
    CHECK(all.upper.x == 60.0);
}
