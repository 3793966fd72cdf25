// The cells of a comparison, without the runner (the planners layer does not include it): their keys
// and seeds, records that belong to other settings, compare.json, and OMPL seeded per cell.
#include "junction/planners/Comparison.h"
#include "junction/planners/ComparisonManifest.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <ompl/util/Console.h>

using namespace junction;
using namespace junction::planners;
namespace fs = std::filesystem;

namespace
{
    PlannerRegistry registry()
    {
        PlannerRegistry planners("planner");
        registerBuiltinPlanners(planners);
        return planners;
    }

    ComparisonSettings tiny(std::vector<std::string> planners)
    {
        ComparisonSettings settings;
        settings.planners = std::move(planners);
        settings.timeLimit = 0.5;
        settings.runs = 2;
        return settings;
    }
} // namespace

TEST_CASE("comparison cells: keys scenario/planner/run in order, planner names, refused duplicates", "[compare]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const PlannerRegistry planners = registry();
    const ComparisonCells cells({resolveScenario("paper-1"), resolveScenario("paper-3")},
                                tiny({"dRRT*", "RRTConnect", "RRTstar:range=5"}), planners, nullptr, "unused");
    REQUIRE(cells.size() == 12);
    CHECK(cells.key(0) == "paper-1/dRRT*/0");
    CHECK(cells.key(1) == "paper-1/dRRT*/1");
    CHECK(cells.key(2) == "paper-1/RRTConnect/0");
    CHECK(cells.key(5) == "paper-1/RRTstar:range=5/1");
    CHECK(cells.key(6) == "paper-3/dRRT*/0");
    CHECK(cells.describe(7) == "paper-3 dRRT* run 2/2");
    CHECK(omplCellSeed(1, "paper-1", "dRRT*", 0) != omplCellSeed(1, "paper-1", "dRRT*", 1));
    CHECK(omplCellSeed(1, "paper-1", "dRRT*", 0) != omplCellSeed(1, "paper-3", "dRRT*", 0));
    CHECK(omplCellSeed(1, "paper-1", "dRRT*", 0) != 0);

    CHECK_THROWS_WITH(ComparisonCells({resolveScenario("paper-1")}, tiny({"PP", "PP"}), planners, nullptr, "unused"),
                      Catch::Contains("planner 'PP' is given twice"));
    CHECK_THROWS_WITH(ComparisonCells({resolveScenario("paper-1"), resolveScenario("paper-1")}, tiny({"PP"}), planners,
                                      nullptr, "unused"),
                      Catch::Contains("scenario 'paper-1' is given twice"));
    CHECK_THROWS_WITH(ComparisonCells({resolveScenario("paper-1")}, tiny({"RRTstr"}), planners, nullptr, "unused"),
                      Catch::Contains("unknown planner 'RRTstr'"));
}

TEST_CASE("comparison cells refuse records and a compare.json made with other settings", "[compare][resume]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const PlannerRegistry planners = registry();
    const std::vector<Scenario> scenarios = {resolveScenario("paper-1")};
    const fs::path dir = fs::path(JUNCTION_BINARY_DIR) / "test-output" / "compare-cells";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const ComparisonSettings settings = tiny({"PP"});
    ComparisonCells cells(scenarios, settings, planners, nullptr, dir.string());
    CHECK_FALSE(cells.isReady());
    cells.ready();
    CHECK(cells.isReady());
    CHECK(fs::exists(dir / "compare.json"));
    const std::string line = cells.run(0);
    CHECK(ComparisonCells::recordKey(line, "here") == "paper-1/PP/0");
    const RunRecord record = runRecordFromJson(line, "here");
    CHECK(record.validated);
    CHECK(record.sumLength == Approx(72.0));
    CHECK(record.wallTime >= record.time);
    CHECK(toJsonLine(runRecordFromJson(line, "here")) == line); // a record reads back as written
    CHECK_THROWS_WITH(runRecordFromJson("{\"problem\":\"sphere\"}", "f:3"), Catch::StartsWith("f:3: not a record"));

    // The same settings accept the record and the manifest.
    ComparisonCells same(scenarios, settings, planners, nullptr, dir.string());
    same.checkRecord(0, line, "f:1");
    same.ready();

    ComparisonSettings other = settings;
    other.timeLimit = 1.0;
    CHECK_THROWS_WITH(ComparisonCells(scenarios, other, planners, nullptr, dir.string()).checkRecord(0, line, "f:1"),
                      Catch::Contains("f:1: run paper-1/PP/0 was made with --time 0.5, this comparison asks for "
                                      "--time 1; use another --out folder"));
    CHECK_THROWS_WITH(ComparisonCells(scenarios, other, planners, nullptr, dir.string()).ready(),
                      Catch::Contains("made with --time 0.5, this one asks for --time 1"));
    other = settings;
    other.seed = 2;
    CHECK_THROWS_WITH(ComparisonCells(scenarios, other, planners, nullptr, dir.string()).checkRecord(0, line, "f:1"),
                      Catch::Contains("another --seed"));
    other = settings;
    other.simplify = true;
    CHECK_THROWS_WITH(ComparisonCells(scenarios, other, planners, nullptr, dir.string()).ready(),
                      Catch::Contains("--simplify off, this one asks for --simplify on"));
    other = settings;
    other.problem.maxStep = 0.2;
    CHECK_THROWS_AS(ComparisonCells(scenarios, other, planners, nullptr, dir.string()).ready(), ComparisonError);
    other = settings;
    other.runs = 1;
    CHECK_THROWS_WITH(ComparisonCells(scenarios, other, planners, nullptr, dir.string()).ready(),
                      Catch::Contains("holds 2 runs per planner, this comparison asks for 1"));
    other = settings;
    other.planners = {"dRRT*"};
    CHECK_THROWS_WITH(ComparisonCells(scenarios, other, planners, nullptr, dir.string()).ready(),
                      Catch::Contains("holds runs of planner 'PP', which this comparison leaves out"));
    CHECK_THROWS_WITH(ComparisonCells({resolveScenario("paper-3")}, settings, planners, nullptr, dir.string()).ready(),
                      Catch::Contains("scenario 'paper-1'"));

    // More runs and planners continue the folder.
    other = settings;
    other.runs = 3;
    other.planners = {"dRRT*", "PP"};
    ComparisonCells(scenarios, other, planners, nullptr, dir.string()).ready();

    // Records without compare.json are refused.
    fs::remove(dir / "compare.json");
    ComparisonCells orphan(scenarios, settings, planners, nullptr, dir.string());
    orphan.checkRecord(0, line, "f:1");
    CHECK_THROWS_WITH(orphan.ready(), Catch::Contains("holds runs but no compare.json"));
}

TEST_CASE("OMPL is seeded per cell: a run's random path does not depend on the cells before it", "[compare]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const PlannerRegistry planners = registry();
    const std::vector<Scenario> scenarios = {resolveScenario("paper-1")};
    const std::string folder = (fs::temp_directory_path() / "junction-test-cells-seeded").string();
    fs::remove_all(folder);
    ComparisonCells alone(scenarios, tiny({"RRTConnect"}), planners, nullptr, folder);
    ComparisonCells beside(scenarios, tiny({"dRRT*", "PP", "RRTConnect"}), planners, nullptr, folder);
    // RRTConnect run 1 alone, and after other planners' runs in the same process.
    const RunRecord a = runRecordFromJson(alone.run(1), "alone");
    beside.run(0);
    beside.run(3);
    const RunRecord b = runRecordFromJson(beside.run(5), "beside");
    const RunRecord c = runRecordFromJson(alone.run(0), "alone");
    REQUIRE(a.planner == "RRTConnect");
    REQUIRE(b.planner == "RRTConnect");
    CHECK(b.run == 1);
    CHECK(a.omplSeed == b.omplSeed);
    REQUIRE(a.validated);
    REQUIRE(b.validated);
    CHECK(a.sumLength == b.sumLength); // RRTConnect stops at its first solution: the same path
    CHECK(a.ompl.properties.at("ompl seed INTEGER") == std::to_string(a.omplSeed));
    CHECK(c.omplSeed != a.omplSeed);
}

TEST_CASE("compare records and compare.json refuse counts and seeds that are not whole numbers in range",
          "[compare][resume]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const PlannerRegistry planners = registry();
    const fs::path dir = fs::path(JUNCTION_BINARY_DIR) / "test-output" / "compare-cells-ranges";
    fs::remove_all(dir);
    fs::create_directories(dir);
    ComparisonCells cells({resolveScenario("paper-1")}, tiny({"PP"}), planners, nullptr, dir.string());
    cells.ready();
    const std::string line = cells.run(0);
    auto with = [&](const std::string &field, const std::string &value)
    {
        std::string changed = line;
        const std::string key = "\"" + field + "\":";
        const auto at = changed.find(key) + key.size();
        changed.replace(at, changed.find_first_of(",}", at) - at, value);
        return changed;
    };
    // nlohmann's get<unsigned>() would cast these (undefined behaviour for the too large ones).
    CHECK_THROWS_WITH(runRecordFromJson(with("run", "2.5"), "runs:4"),
                      "runs:4: field 'run': expected a whole number in [0, 4294967295], got 2.5");
    CHECK_THROWS_WITH(runRecordFromJson(with("ompl_seed", "4294967296"), "runs:4"),
                      Catch::StartsWith("runs:4: field 'ompl_seed': expected a whole number in [0, 4294967295]"));
    CHECK_THROWS_WITH(runRecordFromJson(with("waits", "-1"), "runs:4"),
                      Catch::StartsWith("runs:4: field 'waits': expected a whole number"));
    CHECK_THROWS_WITH(runRecordFromJson(with("seed", "1e30"), "runs:4"),
                      Catch::StartsWith("runs:4: field 'seed': expected a whole number"));
    CHECK_THROWS_WITH(runRecordFromJson(with("started", "1e300"), "runs:4"),
                      Catch::StartsWith("runs:4: field 'ompl': field 'started': expected a whole number"));
    CHECK_NOTHROW(runRecordFromJson(with("run", "0"), "runs:4"));

    const std::string manifest = comparisonManifestPath(dir.string());
    std::ifstream in(manifest);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("\"runs\": 2"), 9, "\"runs\": 1e10");
    std::ofstream(manifest) << text;
    CHECK_THROWS_WITH(readComparisonManifest(manifest),
                      manifest + ": field 'runs': expected a whole number in [0, 4294967295], got 10000000000.0");
}

TEST_CASE("compare --simplify runs OMPL's PathSimplifier on the composite problem, and each validated run's plan "
          "is written",
          "[compare]")
{
    // Benchmark's simplify step used SimpleSetup's simplifier, which SimpleSetup makes only in
    // setup(), never called by Benchmark: a null pointer, a segfault for every planner.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const PlannerRegistry planners = registry();
    const std::vector<Scenario> scenarios = {resolveScenario("paper-3")};
    const std::string folder = (fs::temp_directory_path() / "junction-test-cells-simplify").string();
    fs::remove_all(folder);
    ComparisonSettings raw = tiny({"RRTConnect", "PP"});
    raw.runs = 1;
    ComparisonSettings simplified = raw;
    simplified.simplify = true;
    ComparisonCells before(scenarios, raw, planners, nullptr, folder + "/raw");
    ComparisonCells after(scenarios, simplified, planners, nullptr, folder + "/simplified");
    for (std::size_t cell = 0; cell < 2; ++cell)
    {
        const RunRecord r = runRecordFromJson(before.run(cell), "raw");
        const RunRecord s = runRecordFromJson(after.run(cell), "simplified");
        INFO(s.planner << ": " << s.note);
        REQUIRE(r.validated);
        REQUIRE(s.solved);
        CHECK(s.ompl.properties.count("simplification time REAL") == 1);
        if (s.validated) // the same first path (same seed), shortcut
        {
            CHECK(s.sumLength <= r.sumLength + 1e-9);
            CHECK(fs::exists(comparisonPlanPath(folder + "/simplified", "paper-3", s.planner, 0)));
        }
    }
    fs::remove_all(folder);
}
