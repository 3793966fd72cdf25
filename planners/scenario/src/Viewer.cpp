#include "junction/planners/scenario/Viewer.h"

#include "ViewerTemplate.h" // generated from viewer/plan.html
#include "junction/framework/Colour.h"
#include "junction/planners/scenario/PlanningError.h"
#include "junction/planners/scenario/ScenarioJson.h"
#include "junction/planners/scenario/Svg.h"

#include <cmath>

namespace junction::planners
{
    namespace
    {
        /** JSON inside <script>: "</" would end the element, so it is written "<\/" (the same string). */
        std::string scriptSafe(const std::string &json)
        {
            std::string out;
            out.reserve(json.size());
            for (std::size_t i = 0; i < json.size(); ++i)
            {
                out += json[i];
                if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/')
                    out += '\\';
            }
            return out;
        }

        /** The robot's index in the scenario (its colour in the pictures), else past the last. */
        std::size_t indexOf(const Scenario &scenario, const nlohmann::json &id)
        {
            for (std::size_t i = 0; i < scenario.robots.size(); ++i)
                if (id.is_string() && scenario.robots[i].id == id.get<std::string>())
                    return i;
            return scenario.robots.size();
        }

        nlohmann::ordered_json finiteOrNull(double v)
        {
            return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
        }
    } // namespace

    nlohmann::ordered_json viewerMeasures(const Solution &solution)
    {
        const ValidationReport report = validateSolution(solution);
        nlohmann::ordered_json m = nlohmann::ordered_json::object();
        m["sum of lengths"] = solution.cost;
        m["makespan"] = report.makespan;
        // The time measures when the solution has them (top-level keys or metrics).
        for (const char *key : {"flowtime", "delay", "total_delay", "mean_delay", "max_delay"})
        {
            if (solution.extra.contains(key) && solution.extra[key].is_number())
                m[key] = solution.extra[key].get<double>();
            else if (solution.metrics.count(key))
                m[key] = finiteOrNull(solution.metrics.at(key));
        }
        m["min clearance"] = finiteOrNull(report.minClearance);
        m["min map clearance"] = finiteOrNull(report.minMapClearance);
        m["valid"] = report.valid ? "yes" : "no: " + report.reason;
        return m;
    }

    std::string viewerPage(const std::vector<ViewerPlan> &plans, const std::string &title)
    {
        if (plans.empty())
            throw PlanningError("viewer: no plan to show");
        nlohmann::ordered_json data = nlohmann::ordered_json::object();
        data["title"] = title;
        data["plans"] = nlohmann::ordered_json::array();
        for (const ViewerPlan &p : plans)
        {
            const nlohmann::json solution = solutionToJson(p.solution);
            nlohmann::json robots = nlohmann::json::array();
            for (const nlohmann::json &r : solution["robots"])
                robots.push_back({{"id", r["id"]},
                                  {"length", r["length"]},
                                  {"width", r["width"]},
                                  {"waypoints", r["trajectory"]},
                                  {"colour", robotColour(indexOf(p.solution.scenario, r["id"]))},
                                  // the id's text: darkened for the white halo it is drawn on
                                  {"ink", legibleOn(robotColour(indexOf(p.solution.scenario, r["id"])), "#ffffff")}});
            nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
            for (const auto &[key, value] : p.solution.metrics)
                metrics[key] = finiteOrNull(value);
            nlohmann::ordered_json plan = nlohmann::ordered_json::object();
            plan["label"] = p.label;
            plan["scenario"] = scenarioToJson(p.solution.scenario);
            plan["robots"] = robots;
            plan["measures"] = viewerMeasures(p.solution);
            plan["metrics"] = std::move(metrics);
            plan["lattices"] = p.lattices;
            data["plans"].push_back(std::move(plan));
        }
        std::string page = kViewerTemplate;
        const std::string placeholder = "@JUNCTION_DATA@";
        const std::size_t at = page.find(placeholder);
        if (at == std::string::npos)
            throw std::logic_error("viewer template without its data placeholder");
        page.replace(at, placeholder.size(), scriptSafe(data.dump()));
        return page;
    }
} // namespace junction::planners
