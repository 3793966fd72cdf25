#include "junction/planners/ComparisonManifest.h"

#include "junction/framework/study/JsonFields.h"
#include "junction/planners/ComparisonError.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace junction::planners
{
    using nlohmann::json;

    namespace
    {
        std::string shortest(double v)
        {
            std::ostringstream out;
            out << v;
            return out.str();
        }

        std::string advice()
        {
            return "; use another --out folder, or remove this one to start over";
        }

        template <typename T>
        void requireSame(const std::string &folder, const std::string &option, const T &before, const T &now,
                         const std::string &beforeText, const std::string &nowText)
        {
            if (!(before == now))
                throw ComparisonError("compare: '" + folder + "' holds a comparison made with " + option + " " +
                                      beforeText + ", this one asks for " + option + " " + nowText + advice());
        }

        void requireAll(const std::string &folder, const std::string &what, const std::vector<std::string> &before,
                        const std::vector<std::string> &now)
        {
            for (const std::string &item : before)
                if (std::find(now.begin(), now.end(), item) == now.end())
                    throw ComparisonError("compare: '" + folder + "' holds runs of " + what + " '" + item +
                                          "', which this comparison leaves out" + advice());
        }
    } // namespace

    std::string comparisonManifestPath(const std::string &folder)
    {
        return (std::filesystem::path(folder) / "compare.json").string();
    }

    std::string toJson(const ComparisonManifest &m)
    {
        const json j = {{"kind", "compare"},      {"scenarios", m.scenarios},
                        {"planners", m.planners}, {"time", m.time},
                        {"runs", m.runs},         {"seed", m.seed},
                        {"max_step", m.maxStep},  {"goal_tolerance", m.goalTolerance},
                        {"simplify", m.simplify}, {"memory", m.memory}};
        return j.dump(2) + "\n";
    }

    ComparisonManifest readComparisonManifest(const std::string &path)
    {
        std::ifstream in(path);
        if (!in)
            throw ComparisonError("compare: cannot read '" + path + "'");
        try
        {
            const json j = json::parse(in);
            ComparisonManifest m;
            m.scenarios = j.at("scenarios").get<std::vector<std::string>>();
            m.planners = j.at("planners").get<std::vector<std::string>>();
            m.time = j.at("time").get<double>();
            m.runs = jsonField<unsigned int, ComparisonError>(j, "runs", path);
            m.seed = jsonField<std::uint64_t, ComparisonError>(j, "seed", path);
            m.maxStep = j.at("max_step").get<double>();
            m.goalTolerance = j.at("goal_tolerance").get<double>();
            m.simplify = j.at("simplify").get<bool>();
            m.memory = j.at("memory").get<double>();
            return m;
        }
        catch (const json::exception &e)
        {
            throw ComparisonError("compare: '" + path + "' is not a comparison manifest: " + e.what());
        }
    }

    void checkContinues(const ComparisonManifest &before, const ComparisonManifest &now, const std::string &folder)
    {
        requireSame(folder, "--time", before.time, now.time, shortest(before.time), shortest(now.time));
        requireSame(folder, "--seed", before.seed, now.seed, std::to_string(before.seed), std::to_string(now.seed));
        requireSame(folder, "--max-step", before.maxStep, now.maxStep, shortest(before.maxStep), shortest(now.maxStep));
        requireSame(folder, "--goal-tolerance", before.goalTolerance, now.goalTolerance, shortest(before.goalTolerance),
                    shortest(now.goalTolerance));
        requireSame(folder, "--simplify", before.simplify, now.simplify, std::string(before.simplify ? "on" : "off"),
                    std::string(now.simplify ? "on" : "off"));
        requireSame(folder, "--memory", before.memory, now.memory, shortest(before.memory), shortest(now.memory));
        requireAll(folder, "scenario", before.scenarios, now.scenarios);
        requireAll(folder, "planner", before.planners, now.planners);
        if (now.runs < before.runs)
            throw ComparisonError("compare: '" + folder + "' holds " + std::to_string(before.runs) +
                                  " runs per planner, this comparison asks for " + std::to_string(now.runs) + advice());
    }
} // namespace junction::planners
