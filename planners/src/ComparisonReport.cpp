#include "junction/planners/ComparisonReport.h"

#include "junction/framework/Format.h"
#include "junction/planners/scenario/Svg.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>

namespace junction::planners
{
    namespace
    {
        std::string csvField(const std::string &s)
        {
            if (s.find_first_of(",\"\n") == std::string::npos)
                return s;
            std::string out = "\"";
            for (char c : s)
                out += c == '"' ? std::string("\"\"") : std::string(1, c);
            return out + "\"";
        }

        std::string csvNumber(double v)
        {
            if (std::isnan(v))
                return {};
            std::ostringstream out;
            out << std::setprecision(10) << v;
            return out.str();
        }

        double median(std::vector<double> v)
        {
            v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
            if (v.empty())
                return std::nan("");
            std::sort(v.begin(), v.end());
            const std::size_t m = v.size() / 2;
            return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
        }

        std::string escapeCell(const std::string &s)
        {
            std::string out;
            for (char c : s)
                out += c == '|' ? std::string("\\|") : std::string(1, c);
            return out;
        }

        struct Column
        {
            std::string scenario;
            std::size_t robots;
        };

        /** Scenarios by number of robots, then name; planners in the order they first appear. */
        void layout(const std::vector<RunRecord> &runs, std::vector<Column> &columns,
                    std::vector<std::string> &planners)
        {
            for (const RunRecord &r : runs)
            {
                if (std::none_of(columns.begin(), columns.end(),
                                 [&](const Column &c) { return c.scenario == r.scenario; }))
                    columns.push_back({r.scenario, r.robots});
                if (std::find(planners.begin(), planners.end(), r.planner) == planners.end())
                    planners.push_back(r.planner);
            }
            std::stable_sort(columns.begin(), columns.end(),
                             [](const Column &a, const Column &b)
                             { return a.robots != b.robots ? a.robots < b.robots : a.scenario < b.scenario; });
        }

        std::vector<const RunRecord *> select(const std::vector<RunRecord> &runs, const std::string &planner,
                                              const std::string &scenario)
        {
            std::vector<const RunRecord *> out;
            for (const RunRecord &r : runs)
                if (r.planner == planner && r.scenario == scenario)
                    out.push_back(&r);
            return out;
        }

        using CellFunction = std::function<std::string(const std::vector<const RunRecord *> &)>;

        void table(std::ostringstream &out, const std::vector<RunRecord> &runs, const std::vector<Column> &columns,
                   const std::vector<std::string> &planners, const CellFunction &cell)
        {
            out << "| planner |";
            for (const Column &c : columns)
                out << " " << c.scenario << " (" << c.robots << ") |";
            out << "\n|---|";
            for (std::size_t k = 0; k < columns.size(); ++k)
                out << "---|";
            out << "\n";
            for (const std::string &p : planners)
            {
                out << "| " << escapeCell(p) << " |";
                for (const Column &c : columns)
                {
                    const auto selected = select(runs, p, c.scenario);
                    out << " " << (selected.empty() ? std::string("") : cell(selected)) << " |";
                }
                out << "\n";
            }
            out << "\n";
        }

        std::vector<double> validatedValues(const std::vector<const RunRecord *> &runs, double RunRecord::*field)
        {
            std::vector<double> v;
            for (const RunRecord *r : runs)
                if (r->validated)
                    v.push_back(r->*field);
            return v;
        }
    } // namespace

    std::string comparisonCsv(const std::vector<RunRecord> &runs)
    {
        std::ostringstream out;
        out << "scenario,robots,planner,run,status,solved,validated,time,first_solution_time,sum_path_length,makespan,"
               "waits,note,flowtime,delay,min_clearance\n";
        for (const RunRecord &r : runs)
        {
            out << csvField(r.scenario) << "," << r.robots << "," << csvField(r.planner) << "," << r.run << ","
                << csvField(r.status) << "," << (r.solved ? 1 : 0) << "," << (r.validated ? 1 : 0) << ","
                << csvNumber(r.time) << "," << csvNumber(r.firstSolution) << ","
                << (r.validated ? csvNumber(r.sumLength) : "") << "," << (r.validated ? csvNumber(r.makespan) : "")
                << "," << (r.validated ? std::to_string(r.waits) : "") << "," << csvField(r.note) << ","
                << (r.validated ? csvNumber(r.flowtime) : "") << "," << (r.validated ? csvNumber(r.delay) : "") << ","
                << (r.validated ? csvNumber(r.minClearance) : "") << "\n";
        }
        return out.str();
    }

    std::string comparisonMarkdown(const std::vector<RunRecord> &runs, const ReportInfo &info)
    {
        std::vector<Column> columns;
        std::vector<std::string> planners;
        layout(runs, columns, planners);
        std::ostringstream out;
        out << "# Junction against OMPL\n\n";
        if (!info.command.empty())
            out << "Command: `" << info.command << "`\n\n";
        out << "Time limit " << formatFixed(info.timeLimit, 1) << " s per run, " << info.runs
            << " runs per planner and "
            << "scenario; wall time " << formatFixed(info.wallSeconds / 60.0, 1) << " min";
        if (!info.machine.empty())
            out << " (" << info.machine << ")";
        out << ". A run succeeds only when its path, completed to the exact goals and turned into "
               "per-robot trajectories, passes the independent validator. Columns: scenario (robots).\n\n";
        if (info.cells > runs.size())
            out << "**Incomplete:** " << runs.size() << " of " << info.cells
                << " runs are in the records (the command was stopped early, e.g. by `--time-limit`); run the "
                   "same command again to add the others.\n\n";

        out << "## Success rate (validated runs / runs)\n\n";
        table(out, runs, columns, planners,
              [](const std::vector<const RunRecord *> &s)
              {
                  std::size_t ok = 0, rejected = 0;
                  for (const RunRecord *r : s)
                  {
                      ok += r->validated ? 1 : 0;
                      rejected += r->solved && !r->validated ? 1 : 0;
                  }
                  std::string cell = std::to_string(ok) + "/" + std::to_string(s.size());
                  if (rejected > 0)
                      cell += " (" + std::to_string(rejected) + " rejected)";
                  return cell;
              });

        out << "## Time to first solution (s, median of validated runs)\n\n";
        table(out, runs, columns, planners,
              [](const std::vector<const RunRecord *> &s)
              { return formatFixed(median(validatedValues(s, &RunRecord::firstSolution)), 2); });

        out << "## Sum of path lengths (median of validated runs; best in brackets)\n\n";
        table(out, runs, columns, planners,
              [](const std::vector<const RunRecord *> &s)
              {
                  const std::vector<double> v = validatedValues(s, &RunRecord::sumLength);
                  if (v.empty())
                      return std::string("-");
                  return formatFixed(median(v), 1) + " (" + formatFixed(*std::min_element(v.begin(), v.end()), 1) + ")";
              });

        out << "## Makespan (median of validated runs)\n\n";
        table(out, runs, columns, planners,
              [](const std::vector<const RunRecord *> &s)
              { return formatFixed(median(validatedValues(s, &RunRecord::makespan)), 1); });

        out << "## Flowtime (sum of arrival times, median of validated runs)\n\n";
        table(out, runs, columns, planners,
              [](const std::vector<const RunRecord *> &s)
              { return formatFixed(median(validatedValues(s, &RunRecord::flowtime)), 1); });

        out << "## Delay (sum of arrival - path length / speed, median of validated runs)\n\n";
        table(out, runs, columns, planners,
              [](const std::vector<const RunRecord *> &s)
              { return formatFixed(median(validatedValues(s, &RunRecord::delay)), 1); });

        const std::vector<std::string> scatter = scatterScenarios(runs);
        if (!scatter.empty())
        {
            out << "## Sum of path lengths against makespan (one point per validated run)\n\n";
            for (const std::string &s : scatter)
                out << "![" << s << ": sum of path lengths against makespan](" << scatterFile(s) << ")\n\n";
        }

        std::map<std::string, std::size_t> reasons;
        for (const RunRecord &r : runs)
            if (!r.validated && !r.note.empty())
                ++reasons[r.planner + " on " + r.scenario + ": " + r.note];
        if (!reasons.empty())
        {
            out << "## Failures with a reason\n\n";
            for (const auto &[reason, count] : reasons)
                out << "- " << reason << (count > 1 ? " (" + std::to_string(count) + " runs)" : std::string()) << "\n";
            out << "\n";
        }
        return out.str();
    }

    std::vector<std::string> scatterScenarios(const std::vector<RunRecord> &runs)
    {
        std::vector<Column> columns;
        std::vector<std::string> planners;
        layout(runs, columns, planners);
        std::vector<std::string> out;
        for (const Column &c : columns)
            if (std::any_of(runs.begin(), runs.end(),
                            [&](const RunRecord &r) { return r.scenario == c.scenario && r.validated; }))
                out.push_back(c.scenario);
        return out;
    }

    std::string scatterFile(const std::string &scenario)
    {
        return "scatter-" + scenario + ".svg";
    }

    std::string comparisonScatter(const std::vector<RunRecord> &runs, const std::string &scenario)
    {
        std::vector<Column> columns;
        std::vector<std::string> planners;
        layout(runs, columns, planners);
        std::vector<ScatterSeries> series;
        for (const std::string &p : planners)
        {
            ScatterSeries s{p, {}};
            for (const RunRecord &r : runs)
                if (r.scenario == scenario && r.planner == p && r.validated && std::isfinite(r.sumLength) &&
                    std::isfinite(r.makespan))
                    s.points.push_back({r.sumLength, r.makespan});
            series.push_back(std::move(s));
        }
        return scatterPicture(scenario + ": sum of path lengths against makespan (validated runs)",
                              "sum of path lengths", "makespan", series);
    }
} // namespace junction::planners
