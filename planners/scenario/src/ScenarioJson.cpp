#include "junction/planners/scenario/ScenarioJson.h"

#include <cmath>

namespace junction::planners
{
    namespace
    {
        nlohmann::json point(const Vec2 &p)
        {
            return nlohmann::json::array({p.x, p.y});
        }

        nlohmann::json pose(const Pose &p)
        {
            return nlohmann::json::array({p.x, p.y, p.theta});
        }

        /** Planner values are kept as text; write numbers and booleans with their JSON types. */
        nlohmann::json plannerValue(const std::string &text)
        {
            if (text == "true" || text == "false")
                return text == "true";
            std::size_t used = 0;
            try
            {
                const double v = std::stod(text, &used);
                if (used == text.size() && std::isfinite(v))
                {
                    if (text.find_first_of(".eE") == std::string::npos && std::abs(v) < 9.0e15)
                        return static_cast<long long>(v);
                    return v;
                }
            }
            catch (const std::exception &)
            {
            }
            return text;
        }
    } // namespace

    nlohmann::json scenarioToJson(const Scenario &s)
    {
        nlohmann::json obstacles = nlohmann::json::array();
        for (const Polygon &poly : s.map.obstacles)
        {
            nlohmann::json ring = nlohmann::json::array();
            for (const Vec2 &p : poly)
                ring.push_back(point(p));
            obstacles.push_back(std::move(ring));
        }
        nlohmann::json robots = nlohmann::json::array();
        for (const RobotSpec &r : s.robots)
        {
            nlohmann::json reference = nlohmann::json::array();
            for (const Vec2 &p : r.reference)
                reference.push_back(point(p));
            nlohmann::json robot = {{"id", r.id},
                                    {"length", r.length},
                                    {"width", r.width},
                                    {"max_speed", r.maxSpeed},
                                    {"start", pose(r.start)},
                                    {"goal", pose(r.goal)},
                                    {"reference", std::move(reference)}};
            if (r.referenceComputed)
                robot["reference_computed"] = true;
            robots.push_back(std::move(robot));
        }
        nlohmann::json planner = nlohmann::json::object();
        for (const auto &[key, value] : s.planner)
            planner[key] = plannerValue(value);
        return {{"name", s.name},
                {"description", s.description},
                {"map", {{"size", {s.map.width, s.map.height}}, {"obstacles", std::move(obstacles)}}},
                {"robots", std::move(robots)},
                {"planner", std::move(planner)}};
    }
} // namespace junction::planners
