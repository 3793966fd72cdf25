#include "junction/framework/AtomicFile.h"
#include "junction/planners/Comparison.h"
#include "junction/planners/ComparisonReport.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ompl/util/Console.h>
#include <sstream>

using namespace junction;
using namespace junction::planners;
namespace fs = std::filesystem;

namespace
{
    std::string slurp(const std::string &path)
    {
        std::ifstream in(path);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    std::string capture(const std::string &command)
    {
        std::string out;
        FILE *pipe = ::popen(command.c_str(), "r");
        REQUIRE(pipe != nullptr);
        char buffer[512];
        while (std::fgets(buffer, sizeof buffer, pipe) != nullptr)
            out += buffer;
        CHECK(::pclose(pipe) == 0);
        return out;
    }
} // namespace

TEST_CASE("a comparison on paper-1 validates every path, writes an OMPL log that ompl_benchmark_statistics "
          "loads, and reports by planner",
          "[compare][benchmark]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ComparisonSettings settings;
    settings.planners = {"dRRT*", "PP", "RRTConnect"};
    settings.timeLimit = 1.0;
    settings.runs = 2;
    PlannerRegistry planners("planner");
    registerBuiltinPlanners(planners);
    const fs::path dir = fs::path(JUNCTION_BINARY_DIR) / "test-output" / "benchmark-log";
    fs::remove_all(dir);
    // The cells one after the other, as the runner runs them with --jobs 1 (the planners layer does
    // not include the runner; tests/cli runs the whole command).
    fs::create_directories(dir);
    ComparisonCells cells({resolveScenario("paper-1")}, settings, planners, nullptr, dir.string());
    REQUIRE(cells.size() == 6);
    cells.ready();
    {
        std::ofstream records(dir / "results.jsonl");
        for (std::size_t i = 0; i < cells.size(); ++i)
            records << cells.run(i) << "\n";
    }
    const ComparisonSummary result = cells.render((dir / "results.jsonl").string(), "", "");
    REQUIRE(result.runs.size() == 6);
    std::vector<std::string> order;
    for (const RunRecord &r : result.runs)
        order.push_back(r.planner + "#" + std::to_string(r.run));
    CHECK(order == std::vector<std::string>{"dRRT*#0", "dRRT*#1", "PP#0", "PP#1", "RRTConnect#0", "RRTConnect#1"});
    for (const RunRecord &r : result.runs)
    {
        INFO(r.planner << " run " << r.run << ": " << r.note);
        CHECK(r.robots == 2);
        CHECK(r.time <= settings.timeLimit + 0.5);
        if (r.solved)
            CHECK(r.validated); // whatever OMPL calls exact passes the independent validator here
        if (r.planner != "RRTConnect")
        {
            CHECK(r.validated);
            CHECK(r.status == "Exact solution");
            CHECK(r.sumLength == Approx(72.0)); // straight lines, found on the lattices
            CHECK(r.firstSolution <= r.time);
        }
    }

    // The one log of the scenario, joined from the six single-run benchmarks.
    const std::string log = (dir / "paper-1.log").string();
    const std::string db = (dir / "paper-1.db").string();
    const std::string logText = slurp(log);
    CHECK(logText.find("sum path length REAL") != std::string::npos);
    CHECK(logText.find("ompl seed INTEGER") != std::string::npos);
    CHECK(logText.find("3 planners\n") != std::string::npos);
    CHECK(logText.find("2 runs per planner\n") != std::string::npos);
    CHECK(logText.find("Planner RRTConnect specs:") != std::string::npos);
    capture("ompl_benchmark_statistics '" + log + "' -d '" + db + "' 2>&1");
    const std::string script = (dir / "query.py").string();
    writeFileAtomically(script, "import sqlite3, sys\n"
                                "c = sqlite3.connect(sys.argv[1])\n"
                                "cols = [r[1] for r in c.execute('PRAGMA table_info(runs)')]\n"
                                "print(all(k in cols for k in ('sum_path_length', 'makespan', 'waits', 'validated')))\n"
                                "print(c.execute('SELECT COUNT(*), SUM(validated) FROM runs').fetchone())\n"
                                "print(c.execute(\"SELECT COUNT(*) FROM runs JOIN plannerConfigs p ON p.id = "
                                "runs.plannerid WHERE p.name = 'geometric_dRRT*' AND validated = 1 AND "
                                "ABS(sum_path_length - 72) < 1e-6\").fetchone()[0])\n"
                                "print(c.execute('SELECT robots FROM experiments').fetchone()[0])\n"
                                "print(c.execute('SELECT COUNT(*) FROM experiments').fetchone()[0])\n");
    const std::string out = capture("python3 '" + script + "' '" + db + "'");
    std::istringstream lines(out);
    std::string hasColumns, counts, drrtRuns, robots, experiments;
    std::getline(lines, hasColumns);
    std::getline(lines, counts);
    std::getline(lines, drrtRuns);
    std::getline(lines, robots);
    std::getline(lines, experiments);
    CHECK(hasColumns == "True");
    std::size_t validated = 0;
    for (const RunRecord &r : result.runs)
        validated += r.validated ? 1 : 0;
    CHECK(counts == "(6, " + std::to_string(validated) + ")");
    CHECK(drrtRuns == "2");
    CHECK(robots == "2");
    CHECK(experiments == "1");

    // runs.csv and report.md are rendered from the records.
    CHECK(slurp((dir / "runs.csv").string()) == comparisonCsv(result.runs));
    CHECK(slurp((dir / "report.md").string()) == result.report);

    const std::string csv = comparisonCsv(result.runs);
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 7);
    CHECK(csv.rfind("scenario,robots,planner,run,status,solved,validated,time,first_solution_time,", 0) == 0);
    ReportInfo info;
    info.command = "junction compare --scenario paper-1";
    info.timeLimit = 1.0;
    info.runs = 2;
    const std::string md = comparisonMarkdown(result.runs, info);
    CHECK(md.find("| planner | paper-1 (2) |") != std::string::npos);
    CHECK(md.find("| dRRT* | 2/2 |") != std::string::npos);
    CHECK(md.find("| PP | 2/2 |") != std::string::npos);
    CHECK(md.find("`junction compare --scenario paper-1`") != std::string::npos);
    // Every measure of every validated run, and one length-against-makespan picture per scenario.
    CHECK(csv.find(",note,flowtime,delay,min_clearance\n") != std::string::npos);
    for (const RunRecord &r : result.runs)
        if (r.validated)
        {
            // The record holds ten significant digits (OMPL's run properties are text).
            CHECK(r.flowtime >= r.makespan - 1e-6);
            CHECK(r.flowtime <= 2.0 * r.makespan + 1e-6);
            CHECK(r.delay >= 0.0);
            CHECK(r.delay <= r.flowtime);
        }
    CHECK(md.find("## Flowtime") != std::string::npos);
    CHECK(md.find("## Delay") != std::string::npos);
    CHECK(md.find("](scatter-paper-1.svg)") != std::string::npos);
    CHECK(scatterScenarios(result.runs) == std::vector<std::string>{"paper-1"});
    const std::string svg = slurp((dir / scatterFile("paper-1")).string());
    CHECK(svg == comparisonScatter(result.runs, "paper-1"));
    CHECK(svg.find("<svg") != std::string::npos);
    CHECK(svg.find(">dRRT*<") != std::string::npos);
    CHECK(svg.find(">PP<") != std::string::npos);
}
