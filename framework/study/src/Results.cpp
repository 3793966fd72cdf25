#include "junction/framework/study/Results.h"

#include "junction/framework/study/JsonFields.h"
#include "junction/framework/study/JsonLines.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace junction
{
    namespace
    {
        using nlohmann::json;
        using ordered = nlohmann::ordered_json; // written files keep the documented field order

        constexpr double kInf = std::numeric_limits<double>::infinity();

        /** JSON has no infinity: a non-finite number is stored as null. */
        ordered jsonNumber(double v)
        {
            return std::isfinite(v) ? ordered(v) : ordered(nullptr);
        }

        /** A cost: null reads back as +inf (the observer maps every non-finite cost to +inf). */
        double cost(const json &j, const std::string &where, const char *key)
        {
            if (!j.is_null() && !j.is_number())
                throw ResultsError(where + ": field '" + key + "': expected a number or null");
            return j.is_null() ? kInf : j.get<double>();
        }

        /** nlohmann's message without its "[json.exception.KIND.N] " prefix. */
        std::string jsonMessage(const json::exception &e)
        {
            const std::string what = e.what();
            const auto end = what.find("] ");
            return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? what.substr(end + 2) : what;
        }

        json parseJson(const std::string &text, const std::string &where, const char *what)
        {
            try
            {
                return json::parse(text);
            }
            catch (const json::exception &e) // parse_error, and out_of_range for a number beyond a double
            {
                throw ResultsError(where + ": " + what + ": " + jsonMessage(e));
            }
        }

        template <class T> T field(const json &j, const char *key, const std::string &where)
        {
            return jsonField<T, ResultsError>(j, key, where);
        }
    } // namespace

    double RunRecord::bestAt(std::size_t k) const
    {
        double best = kInf;
        for (const auto &[from, value] : improvements)
        {
            if (from > k)
                break;
            best = value;
        }
        return best;
    }

    std::vector<double> RunRecord::trace() const
    {
        std::vector<double> out;
        out.reserve(evaluations);
        for (std::size_t i = 0; i < improvements.size(); ++i)
        {
            const std::size_t until = i + 1 < improvements.size() ? improvements[i + 1].first - 1 : evaluations;
            out.resize(until, improvements[i].second);
        }
        return out;
    }

    std::vector<std::pair<std::size_t, double>> RunRecord::compress(const std::vector<double> &trace)
    {
        std::vector<std::pair<std::size_t, double>> out;
        for (std::size_t k = 0; k < trace.size(); ++k)
            if (out.empty() || trace[k] != out.back().second)
                out.emplace_back(k + 1, trace[k]);
        return out;
    }

    std::string toJsonLine(const RunRecord &r)
    {
        ordered metrics = ordered::object();
        for (const auto &[key, value] : r.metrics)
            metrics[key] = jsonNumber(value);
        ordered trace = ordered::array();
        for (const auto &[k, value] : r.improvements)
            trace.push_back(ordered::array({ordered(k), jsonNumber(value)}));
        ordered j = {{"problem", r.problem},
                     {"optimizer", r.optimizer},
                     {"spec", r.spec},
                     {"run", r.run},
                     {"seed", r.seed},
                     {"problem_seed", r.problemSeed},
                     {"budget", r.budget},
                     {"evaluations", r.evaluations},
                     {"best_cost", jsonNumber(r.bestCost)},
                     {"feasible", r.feasible},
                     {"best_x", r.bestX},
                     {"wall_time", r.wallTime}};
        if (r.cpuTime)
            j["cpu_time"] = *r.cpuTime;
        j["metrics"] = metrics;
        j["trace"] = trace;
        if (!r.stopped.empty())
            j["stopped"] = r.stopped;
        return j.dump();
    }

    std::string toJson(const StudyManifest &m)
    {
        ordered optimizers = ordered::array();
        for (const auto &o : m.optimizers)
            optimizers.push_back(ordered{{"label", o.label}, {"spec", o.spec}, {"canonical", o.canonical}});
        ordered j = {{"name", m.name},           {"description", m.description},
                     {"source", m.source},       {"problems", m.problems},
                     {"optimizers", optimizers}, {"runs", m.runs},
                     {"budget", m.budget},       {"seed", m.seed}};
        if (m.seeding != "derived")
            j["seeding"] = m.seeding;
        if (!m.instanceParameter.empty())
            j["instance_parameter"] = m.instanceParameter;
        if (!m.budgets.empty())
            j["budgets"] = m.budgets;
        return j.dump(2) + "\n";
    }

    StudyManifest readManifest(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw ResultsError("cannot read '" + path + "': " + std::strerror(errno));
        std::ostringstream text;
        text << in.rdbuf();
        const json j = parseJson(text.str(), path, "not valid JSON");
        StudyManifest m;
        m.name = field<std::string>(j, "name", path);
        m.description = field<std::string>(j, "description", path);
        m.source = field<std::string>(j, "source", path);
        m.problems = field<std::vector<std::string>>(j, "problems", path);
        const json optimizers = field<json>(j, "optimizers", path);
        for (const auto &o : optimizers)
            m.optimizers.push_back({field<std::string>(o, "label", path), field<std::string>(o, "spec", path),
                                    field<std::string>(o, "canonical", path)});
        m.runs = field<std::size_t>(j, "runs", path);
        m.budget = field<std::size_t>(j, "budget", path);
        m.seed = field<std::uint64_t>(j, "seed", path);
        if (j.contains("seeding"))
            m.seeding = field<std::string>(j, "seeding", path);
        if (j.contains("instance_parameter"))
            m.instanceParameter = field<std::string>(j, "instance_parameter", path);
        if (j.contains("budgets"))
            m.budgets = field<std::vector<std::size_t>>(j, "budgets", path);
        return m;
    }

    RunRecord recordFromJson(const std::string &line, const std::string &where)
    {
        const json j = parseJson(line, where, "not a JSON record");
        if (!j.is_object())
            throw ResultsError(where + ": a record must be a JSON object");
        RunRecord r;
        r.problem = field<std::string>(j, "problem", where);
        r.optimizer = field<std::string>(j, "optimizer", where);
        r.spec = field<std::string>(j, "spec", where);
        r.run = field<std::size_t>(j, "run", where);
        r.seed = field<std::uint64_t>(j, "seed", where);
        r.problemSeed = field<std::uint64_t>(j, "problem_seed", where);
        r.budget = field<std::size_t>(j, "budget", where);
        r.evaluations = field<std::size_t>(j, "evaluations", where);
        r.bestCost = cost(field<json>(j, "best_cost", where), where, "best_cost");
        r.feasible = field<bool>(j, "feasible", where);
        r.bestX = field<std::vector<double>>(j, "best_x", where);
        r.wallTime = field<double>(j, "wall_time", where);
        if (j.contains("cpu_time"))
            r.cpuTime = field<double>(j, "cpu_time", where);
        const json metrics = field<json>(j, "metrics", where);
        for (const auto &[key, value] : metrics.items())
        {
            if (!value.is_null() && !value.is_number())
                throw ResultsError(where + ": field 'metrics': '" + key + "' must be a number");
            r.metrics[key] = value.is_null() ? std::nan("") : value.get<double>();
        }
        const json trace = field<json>(j, "trace", where);
        for (const auto &entry : trace)
        {
            if (!entry.is_array() || entry.size() != 2 || !entry[0].is_number_unsigned() ||
                !(entry[1].is_number() || entry[1].is_null()))
                throw ResultsError(where + ": field 'trace': expected [evaluation, best cost] pairs");
            const auto k = entry[0].get<std::size_t>();
            if (k == 0 || k > r.evaluations || (!r.improvements.empty() && k <= r.improvements.back().first))
                throw ResultsError(where + ": field 'trace': evaluation counts must increase within 1.." +
                                   std::to_string(r.evaluations));
            r.improvements.emplace_back(k, cost(entry[1], where, "trace"));
        }
        if (r.evaluations > 0 && (r.improvements.empty() || r.improvements.front().first != 1))
            throw ResultsError(where + ": field 'trace': must start at evaluation 1");
        if (j.contains("stopped"))
        {
            r.stopped = field<std::string>(j, "stopped", where);
            if (r.stopped != "time_limit")
                throw ResultsError(where + ": field 'stopped': expected \"time_limit\", got \"" + r.stopped + "\"");
        }
        return r;
    }

    ResultsFile readResults(const std::string &path)
    {
        const JsonLinesFile file = readJsonLines(path);
        ResultsFile out;
        out.completeBytes = file.completeBytes;
        out.truncatedTail = file.truncatedTail; // the write of the last line was cut: its run did not finish
        for (const JsonLine &line : file.lines)
            out.records.push_back(recordFromJson(line.text, path + ":" + std::to_string(line.number)));
        return out;
    }

    bool repairResults(const std::string &path)
    {
        return repairJsonLines(path);
    }
} // namespace junction
