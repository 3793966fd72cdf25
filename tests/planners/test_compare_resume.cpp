// A comparison is a grid of cells run by the one cell runner: interrupted and started again, it runs
// only the missing runs, loses none and duplicates none; its settings are fixed by compare.json.
#include "junction/planners/Comparison.h"
#include "junction/planners/ComparisonReport.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ompl/util/Console.h>
#include <set>
#include <sstream>

using namespace junction;
using namespace junction::planners;
namespace fs = std::filesystem;

namespace
{
    std::vector<std::string> lines(const fs::path &path)
    {
        std::ifstream in(path);
        std::vector<std::string> out;
        for (std::string line; std::getline(in, line);)
            out.push_back(line);
        return out;
    }

    std::string slurp(const fs::path &path)
    {
        std::ifstream in(path);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    void write(const fs::path &path, const std::string &text)
    {
        std::ofstream out(path, std::ios::binary);
        out << text;
    }

    /** The records' cell keys; fails on a duplicate. */
    std::set<std::string> keysOf(const fs::path &results)
    {
        std::set<std::string> keys;
        for (const std::string &line : lines(results))
        {
            const auto j = nlohmann::json::parse(line);
            const std::string key = j.at("scenario").get<std::string>() + "/" + j.at("planner").get<std::string>() +
                                    "/" + std::to_string(j.at("run").get<unsigned>());
            INFO(key);
            CHECK(keys.insert(key).second);
        }
        return keys;
    }

    PlannerRegistry registry()
    {
        PlannerRegistry planners("planner");
        registerOmplPlanners(planners);
        registerLatticePlanners(planners);
        return planners;
    }
} // namespace

TEST_CASE("an interrupted comparison resumes: no run lost, none duplicated, runs.csv lists every run",
          "[compare][resume]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const PlannerRegistry planners = registry();
    const std::vector<Scenario> scenarios = {resolveScenario("paper-1")};
    ComparisonSettings settings;
    settings.planners = {"dRRT*", "PP"};
    settings.timeLimit = 0.5;
    settings.runs = 2;
    const fs::path root = fs::path(JUNCTION_BINARY_DIR) / "test-output" / "compare-resume";
    fs::remove_all(root);
    const fs::path whole = root / "whole", cut = root / "cut";

    const ComparisonSummary reference = runComparison(scenarios, settings, planners, nullptr, whole.string());
    CHECK(reference.completed == 4);
    const std::vector<std::string> records = lines(whole / "results.jsonl");
    REQUIRE(records.size() == 4);

    // A comparison killed while it wrote its third record: two complete lines and half of one.
    fs::create_directories(cut);
    fs::copy_file(whole / "compare.json", cut / "compare.json");
    write(cut / "results.jsonl", records[0] + "\n" + records[1] + "\n" + records[2].substr(0, 40));
    const ComparisonSummary resumed = runComparison(scenarios, settings, planners, nullptr, cut.string());
    CHECK(resumed.repaired);
    CHECK(resumed.skipped == 2);
    CHECK(resumed.completed == 2);
    CHECK(lines(cut / "results.jsonl").size() == 4);
    CHECK(keysOf(cut / "results.jsonl") ==
          std::set<std::string>{"paper-1/dRRT*/0", "paper-1/dRRT*/1", "paper-1/PP/0", "paper-1/PP/1"});
    CHECK(lines(cut / "results.jsonl")[0] == records[0]); // kept as it was
    const std::vector<std::string> csv = lines(cut / "runs.csv");
    REQUIRE(csv.size() == 5);
    CHECK(csv[1].rfind("paper-1,2,dRRT*,0,Exact solution,1,1,", 0) == 0);
    CHECK(csv[2].rfind("paper-1,2,dRRT*,1,Exact solution,1,1,", 0) == 0);
    CHECK(csv[3].rfind("paper-1,2,PP,0,Exact solution,1,1,", 0) == 0);
    CHECK(csv[4].rfind("paper-1,2,PP,1,Exact solution,1,1,", 0) == 0);
    REQUIRE(resumed.runs.size() == 4);
    for (std::size_t i = 0; i < 4; ++i)
    {
        // Seeded per cell: the resumed runs are those of the uninterrupted comparison.
        CHECK(resumed.runs[i].seed == reference.runs[i].seed);
        CHECK(resumed.runs[i].omplSeed == reference.runs[i].omplSeed);
        CHECK(resumed.runs[i].sumLength == reference.runs[i].sumLength);
    }
    CHECK(slurp(cut / "paper-1.log").find("2 runs per planner") != std::string::npos);

    // The same settings again: nothing to run, the outputs are rendered again.
    const ComparisonSummary again = runComparison(scenarios, settings, planners, nullptr, cut.string());
    CHECK(again.skipped == 4);
    CHECK(again.completed == 0);
    CHECK(lines(cut / "runs.csv") == csv);

    // More runs and another planner: only the missing cells run.
    ComparisonSettings more = settings;
    more.runs = 3;
    more.planners = {"dRRT*", "PP", "RRTConnect"};
    const ComparisonSummary extended = runComparison(scenarios, more, planners, nullptr, cut.string());
    CHECK(extended.skipped == 4);
    CHECK(extended.completed == 5);
    CHECK(keysOf(cut / "results.jsonl").size() == 9);
    CHECK(lines(cut / "runs.csv").size() == 10);

    // OMPL is seeded per cell: RRTConnect's random paths are those of a comparison of it alone.
    ComparisonSettings alone = more;
    alone.planners = {"RRTConnect"};
    const ComparisonSummary single = runComparison(scenarios, alone, planners, nullptr, (root / "alone").string());
    REQUIRE(single.runs.size() == 3);
    REQUIRE(extended.runs.size() == 9);
    for (unsigned int run = 0; run < 3; ++run)
    {
        const RunRecord &a = single.runs[run];
        const RunRecord &b = extended.runs[6 + run];
        REQUIRE(b.planner == "RRTConnect");
        CHECK(a.omplSeed == b.omplSeed);
        if (a.validated && b.validated)
            CHECK(a.sumLength == b.sumLength);
        CHECK(a.validated == b.validated);
    }
}

TEST_CASE("a comparison folder refuses other settings and dropped planners or runs", "[compare][resume]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const PlannerRegistry planners = registry();
    const std::vector<Scenario> scenarios = {resolveScenario("paper-1")};
    ComparisonSettings settings;
    settings.planners = {"PP"};
    settings.timeLimit = 0.5;
    settings.runs = 2;
    const fs::path dir = fs::path(JUNCTION_BINARY_DIR) / "test-output" / "compare-refuse";
    fs::remove_all(dir);
    runComparison(scenarios, settings, planners, nullptr, dir.string());
    const std::string before = slurp(dir / "results.jsonl");

    ComparisonSettings other = settings;
    other.timeLimit = 1.0;
    CHECK_THROWS_AS(runComparison(scenarios, other, planners, nullptr, dir.string()), ComparisonError);
    CHECK_THROWS_WITH(runComparison(scenarios, other, planners, nullptr, dir.string()),
                      Catch::Contains("--time") && Catch::Contains("another --out folder"));
    other = settings;
    other.seed = 2;
    CHECK_THROWS_WITH(runComparison(scenarios, other, planners, nullptr, dir.string()),
                      Catch::Contains("another --seed"));
    other = settings;
    other.simplify = true;
    CHECK_THROWS_WITH(runComparison(scenarios, other, planners, nullptr, dir.string()), Catch::Contains("--simplify"));
    other = settings;
    other.runs = 1;
    CHECK_THROWS_WITH(runComparison(scenarios, other, planners, nullptr, dir.string()),
                      Catch::Contains("is not a cell of this comparison"));
    other = settings;
    other.planners = {"dRRT*"};
    CHECK_THROWS(runComparison(scenarios, other, planners, nullptr, dir.string()));
    CHECK(slurp(dir / "results.jsonl") == before); // nothing was run or rewritten
}
