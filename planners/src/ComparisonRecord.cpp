#include "junction/planners/ComparisonRecord.h"

#include "junction/framework/study/JsonFields.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace junction::planners
{
    using nlohmann::json;

    namespace
    {
        template <class T> T field(const json &j, const char *key, const std::string &where)
        {
            return jsonField<T, ComparisonError>(j, key, where);
        }

        json number(double v)
        {
            return std::isfinite(v) ? json(v) : json(nullptr);
        }

        double numberOr(const json &j, const char *key, double fallback)
        {
            const auto it = j.find(key);
            return it == j.end() || it->is_null() ? fallback : it->get<double>();
        }

        json toJson(const BenchmarkRun &b)
        {
            return {{"properties", b.properties}, {"common", b.common},   {"progress_properties", b.progressNames},
                    {"progress", b.progress},     {"host", b.host},       {"cpu_info", b.cpuInfo},
                    {"setup_info", b.setupInfo},  {"started", b.started}, {"duration", b.duration}};
        }

        BenchmarkRun benchmarkRunFrom(const json &j, const std::string &where)
        {
            BenchmarkRun b;
            b.properties = j.at("properties").get<BenchmarkRun::Properties>();
            b.common = j.at("common").get<BenchmarkRun::Properties>();
            b.progressNames = j.at("progress_properties").get<std::vector<std::string>>();
            b.progress = j.at("progress").get<std::vector<BenchmarkRun::Properties>>();
            b.host = j.at("host").get<std::string>();
            b.cpuInfo = j.at("cpu_info").get<std::string>();
            b.setupInfo = j.at("setup_info").get<std::string>();
            b.started = field<std::int64_t>(j, "started", where);
            b.duration = j.at("duration").get<double>();
            return b;
        }
    } // namespace

    std::string runKey(const std::string &scenario, const std::string &planner, unsigned int run)
    {
        return scenario + "/" + planner + "/" + std::to_string(run);
    }

    std::string toJsonLine(const RunRecord &r)
    {
        const json j = {{"kind", "compare"},
                        {"scenario", r.scenario},
                        {"robots", r.robots},
                        {"planner", r.planner},
                        {"spec", r.spec},
                        {"run", r.run},
                        {"seed", r.seed},
                        {"ompl_seed", r.omplSeed},
                        {"time_limit", r.timeLimit},
                        {"status", r.status},
                        {"solved", r.solved},
                        {"validated", r.validated},
                        {"time", number(r.time)},
                        {"first_solution_time", number(r.firstSolution)},
                        {"sum_path_length", number(r.sumLength)},
                        {"makespan", number(r.makespan)},
                        {"flowtime", number(r.flowtime)},
                        {"delay", number(r.delay)},
                        {"min_clearance", number(r.minClearance)},
                        {"waits", r.waits},
                        {"note", r.note},
                        {"wall_time", r.wallTime},
                        {"peak_memory_mb", number(r.peakMemory)},
                        {"ompl", toJson(r.ompl)}};
        // Strict UTF-8 would throw on a planner message with stray bytes; replace them instead.
        return j.dump(-1, ' ', false, json::error_handler_t::replace);
    }

    RunRecord runRecordFromJson(const std::string &line, const std::string &where)
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        try
        {
            const json j = json::parse(line);
            if (j.value("kind", std::string()) != "compare")
                throw ComparisonError(where + ": not a record of junction compare (no \"kind\": \"compare\")");
            RunRecord r;
            r.scenario = j.at("scenario").get<std::string>();
            r.robots = field<std::size_t>(j, "robots", where);
            r.planner = j.at("planner").get<std::string>();
            r.spec = j.at("spec").get<std::string>();
            r.run = field<unsigned int>(j, "run", where);
            r.seed = field<std::uint64_t>(j, "seed", where);
            r.omplSeed = field<std::uint32_t>(j, "ompl_seed", where);
            r.timeLimit = j.at("time_limit").get<double>();
            r.status = j.at("status").get<std::string>();
            r.solved = j.at("solved").get<bool>();
            r.validated = j.at("validated").get<bool>();
            r.time = numberOr(j, "time", nan);
            r.firstSolution = numberOr(j, "first_solution_time", nan);
            r.sumLength = numberOr(j, "sum_path_length", nan);
            r.makespan = numberOr(j, "makespan", nan);
            r.flowtime = numberOr(j, "flowtime", nan);
            r.delay = numberOr(j, "delay", nan);
            r.minClearance = numberOr(j, "min_clearance", nan);
            r.waits = field<std::size_t>(j, "waits", where);
            r.note = j.at("note").get<std::string>();
            r.wallTime = j.at("wall_time").get<double>();
            r.peakMemory = numberOr(j, "peak_memory_mb", nan);
            r.ompl = benchmarkRunFrom(j.at("ompl"), where + ": field 'ompl'");
            return r;
        }
        catch (const json::exception &e)
        {
            throw ComparisonError(where + ": unreadable record: " + e.what());
        }
    }
} // namespace junction::planners
