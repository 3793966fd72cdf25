#include "junction/planners/scenario/Solution.h"

#include "junction/framework/AtomicFile.h"
#include "junction/planners/scenario/Objective.h"
#include "junction/planners/scenario/ScenarioJson.h"

#include <cmath>

namespace junction::planners
{
    namespace
    {
        using nlohmann::json;

        [[noreturn]] void fail(const std::string &source, const std::string &field, const std::string &what)
        {
            throw SolutionError(source + ": " + field + ": " + what);
        }

        const json &required(const json &j, const char *key, const std::string &source, const std::string &where)
        {
            if (!j.is_object() || !j.contains(key))
                fail(source, where.empty() ? key : where + "." + key, "missing");
            return j.at(key);
        }

        double number(const json &j, const std::string &source, const std::string &field)
        {
            if (!j.is_number())
                fail(source, field, "expected a number");
            return j.get<double>();
        }
    } // namespace

    json solutionToJson(const Solution &s)
    {
        json robots = json::array();
        for (const RobotTrajectory &t : s.robots)
        {
            json waypoints = json::array();
            for (const Waypoint &w : t.waypoints)
                waypoints.push_back({w.t, w.pose.x, w.pose.y, w.pose.theta});
            robots.push_back({{"id", t.id},
                              {"length", t.length},
                              {"width", t.width},
                              {"max_speed", t.maxSpeed},
                              {"trajectory", std::move(waypoints)}});
        }
        json out = s.extra.is_object() ? s.extra : json::object();
        out["scenario"] = scenarioToJson(s.scenario);
        out["feasible"] = s.feasible;
        out["cost"] = s.cost;
        out["x"] = s.x;
        out["robots"] = std::move(robots);
        out["seeds"] = s.seeds;
        out["metrics"] = s.metrics;
        return out;
    }

    Solution solutionFromJson(const json &j, const std::string &source)
    {
        if (!j.is_object())
            fail(source, "(top level)", "expected an object with keys scenario, feasible, cost, x, robots");
        Solution s;
        const json &scenario = required(j, "scenario", source, "");
        if (!scenario.is_object())
            fail(source, "scenario", "expected an object");
        try
        {
            s.scenario = parseScenario(scenario.dump(), source + " (scenario)");
        }
        catch (const ScenarioError &e)
        {
            throw SolutionError(e.what());
        }
        const json &feasible = required(j, "feasible", source, "");
        if (!feasible.is_boolean())
            fail(source, "feasible", "expected true or false");
        s.feasible = feasible.get<bool>();
        s.cost = number(required(j, "cost", source, ""), source, "cost");
        if (const auto it = j.find("x"); it != j.end())
        {
            if (!it->is_array())
                fail(source, "x", "expected a list of numbers");
            for (std::size_t k = 0; k < it->size(); ++k)
                s.x.push_back(number((*it)[k], source, "x[" + std::to_string(k) + "]"));
        }
        const json &robots = required(j, "robots", source, "");
        if (!robots.is_array())
            fail(source, "robots", "expected a list of robots");
        for (std::size_t i = 0; i < robots.size(); ++i)
        {
            const std::string field = "robots[" + std::to_string(i) + "]";
            const json &r = robots[i];
            RobotTrajectory t;
            const json &id = required(r, "id", source, field);
            t.id = id.is_string() ? id.get<std::string>() : id.dump();
            const RobotSpec *spec = nullptr;
            for (const RobotSpec &candidate : s.scenario.robots)
                if (candidate.id == t.id)
                    spec = &candidate;
            if (spec == nullptr)
                fail(source, field + ".id", "robot '" + t.id + "' is not in the scenario");
            t.length = r.contains("length") ? number(r["length"], source, field + ".length") : spec->length;
            t.width = r.contains("width") ? number(r["width"], source, field + ".width") : spec->width;
            t.maxSpeed =
                r.contains("max_speed") ? number(r["max_speed"], source, field + ".max_speed") : spec->maxSpeed;
            const json &trajectory = required(r, "trajectory", source, field);
            if (!trajectory.is_array())
                fail(source, field + ".trajectory", "expected a list of [t, x, y, theta]");
            for (std::size_t k = 0; k < trajectory.size(); ++k)
            {
                const std::string wf = field + ".trajectory[" + std::to_string(k) + "]";
                const json &w = trajectory[k];
                if (!w.is_array() || w.size() != 4)
                    fail(source, wf, "expected [t, x, y, theta]");
                t.waypoints.push_back({number(w[0], source, wf),
                                       {number(w[1], source, wf), number(w[2], source, wf), number(w[3], source, wf)}});
            }
            s.robots.push_back(std::move(t));
        }
        if (const auto it = j.find("seeds"); it != j.end() && it->is_object())
            for (const auto &[key, value] : it->items())
                if (value.is_number_unsigned() || value.is_number_integer())
                    s.seeds[key] = value.get<std::uint64_t>();
        if (const auto it = j.find("metrics"); it != j.end() && it->is_object())
            for (const auto &[key, value] : it->items())
                if (value.is_number())
                    s.metrics[key] = value.get<double>();
        for (const auto &[key, value] : j.items())
            if (key != "scenario" && key != "feasible" && key != "cost" && key != "x" && key != "robots" &&
                key != "seeds" && key != "metrics")
                s.extra[key] = value;
        return s;
    }

    Solution readSolution(const std::string &path)
    {
        std::string text;
        try
        {
            text = readFile(path);
        }
        catch (const std::exception &e)
        {
            throw SolutionError(path + ": cannot read the solution file: " + e.what());
        }
        json j;
        try
        {
            j = json::parse(text);
        }
        catch (const json::exception &e) // parse_error, and out_of_range for a number beyond a double
        {
            const std::string what = e.what();
            const auto end = what.find("] "); // drop nlohmann's "[json.exception.KIND.N] "
            throw SolutionError(path + ": not valid JSON: " + (end == std::string::npos ? what : what.substr(end + 2)));
        }
        return solutionFromJson(j, path);
    }

    ValidationReport validateSolution(const Solution &solution, const ValidationSettings &settings)
    {
        ValidationReport report = validateTrajectories(solution.scenario, solution.robots, settings);
        if (!report.valid)
            return report;
        if (!solution.feasible)
        {
            report.valid = false;
            report.reason = "the solution is marked infeasible";
        }
        else
        {
            // The objective the cost measures (objective.name, w, free_flow); absent: sum of lengths.
            Objective objective;
            double freeFlow = 0.0;
            const auto it = solution.extra.find("objective");
            if (it != solution.extra.end())
            {
                try
                {
                    objective = Objective::parse(it->at("name").get<std::string>(), it->value("w", 0.0));
                    freeFlow = it->value("free_flow", 0.0);
                }
                catch (const std::exception &e)
                {
                    report.valid = false;
                    report.reason = std::string("objective: ") + e.what();
                    return report;
                }
            }
            const double measured = objective.value(report, freeFlow);
            if (std::abs(solution.cost - measured) > 1e-6 * std::max(1.0, std::abs(measured)))
            {
                report.valid = false;
                report.reason = "the claimed cost " + std::to_string(solution.cost) +
                                (objective.timed() ? " is not the measured " + objective.name() + " "
                                                   : " is not the measured sum of path lengths ") +
                                std::to_string(measured);
            }
        }
        return report;
    }
} // namespace junction::planners
