// `junction bench scale` at a tiny budget: compare's runs in one folder per scenario (resumed when
// re-run), the optimizer planners' budget from --fes, the table's figures from the records, the
// peak memory of each run, and --grow stopping a planner where it breaks a limit.
#include "CommandRunner.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

using junction::test::fileLines;
using junction::test::runJunction;
using junction::test::scratchFolder;
using junction::test::slurp;

namespace
{
    const std::string kScale = "bench scale --scenario paper-3,grid-2x2-16 --planners 'PP,RADES+dRRT*:seed=pp' "
                               "--runs 2 --fes 4 --time 60";

    /** The rows of the scenario's table with their first `columns` cells. */
    std::vector<std::string> tableRows(const std::string &md, const std::string &scenario, std::size_t columns)
    {
        const std::size_t at = md.find("### " + scenario + " (");
        REQUIRE(at != std::string::npos);
        std::istringstream in(md.substr(at));
        std::vector<std::string> rows;
        std::string line;
        std::getline(in, line); // heading
        std::getline(in, line); // blank
        while (std::getline(in, line) && line.rfind("|", 0) == 0)
        {
            std::size_t end = 0;
            for (std::size_t k = 0; k <= columns && end != std::string::npos; ++k)
                end = line.find('|', end + (k ? 1 : 0));
            rows.push_back(end == std::string::npos ? line : line.substr(0, end + 1));
        }
        return rows;
    }

    std::string oneDecimal(double v)
    {
        char text[32];
        std::snprintf(text, sizeof text, "%.1f", v);
        return text;
    }
} // namespace

TEST_CASE("bench scale runs compare's cells per scenario, resumes, and tables them", "[cli][bench]")
{
    const std::string dir = scratchFolder("bench-scale");
    const auto fresh = runJunction(kScale + " --evaluations 2 --results " + dir + "/runs --out " + dir + "/scale.md");
    INFO(fresh.err);
    REQUIRE(fresh.exitCode == 0);
    CHECK(fresh.out.find("wrote " + dir + "/scale.md (8 runs") != std::string::npos);
    CHECK(fresh.err.find("scale grid-2x2-16") != std::string::npos); // progress on stderr
    const std::string md = slurp(dir + "/scale.md");
    CHECK(md.find("### paper-3 (4 robots)") != std::string::npos);
    CHECK(md.find("### grid-2x2-16 (16 robots)") != std::string::npos);
    CHECK(md.find("already recorded") == std::string::npos);
    // One evaluation of the seeded problem timed per scenario, twice.
    CHECK(md.find("seed=pp ") != std::string::npos);
    CHECK(md.find("median of 2") != std::string::npos);

    for (const std::string scenario : {"paper-3", "grid-2x2-16"})
    {
        const auto lines = fileLines(dir + "/runs/" + scenario + "/results.jsonl");
        REQUIRE(lines.size() == 4);
        double ppLength = NAN;
        for (const std::string &line : lines)
        {
            const auto j = nlohmann::json::parse(line);
            CHECK(j["peak_memory_mb"].get<double>() > 1.0);
            CHECK(j["peak_memory_mb"].get<double>() < 2048.0);
            if (j["planner"] == "PP")
            {
                REQUIRE(j["validated"] == true);
                ppLength = j["sum_path_length"].get<double>();
            }
            else
            {
                CHECK(j["spec"] == "RADES+dRRT*:seed=pp,fes=4"); // --fes is the optimizer planner's budget
                CHECK(j["ompl"]["properties"]["evaluations INTEGER"] == "4");
            }
        }
        // PP is deterministic: both runs give the median the table shows.
        const auto rows = tableRows(md, scenario, 3);
        REQUIRE(rows.size() == 4);
        CHECK(rows[2] == "| PP | 2/2 | " + oneDecimal(ppLength) + " |");
    }

    // Run again: every run is skipped, and the table (without the timing) is the same.
    const auto again = runJunction(kScale + " --evaluations 0 --results " + dir + "/runs");
    REQUIRE(again.exitCode == 0);
    CHECK(again.out.find("8 of the 8 runs were already recorded") != std::string::npos);
    CHECK(again.out.find("One evaluation of each lattice problem") == std::string::npos);
    for (const std::string scenario : {"paper-3", "grid-2x2-16"})
        CHECK(tableRows(again.out, scenario, 8) == tableRows(md, scenario, 8));
}

TEST_CASE("bench scale --grow drops a planner where it breaks a limit and says why", "[cli][bench]")
{
    const std::string dir = scratchFolder("bench-scale-grow");
    const auto r = runJunction("bench scale --grow --grow-robots 4,8 --planners 'PP,dRRT*:iterations=1' --runs 1 "
                               "--time 30 --results " +
                               dir);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    // One iteration solves nothing: dRRT* breaks at the first size and is not run on the next.
    CHECK(r.out.find("| dRRT*:iterations=1 | - | 4 | solved 0/1 |") != std::string::npos);
    CHECK(r.out.find("| PP | 8 | - | held every limit |") != std::string::npos);
    CHECK(r.out.find("### grid-2x2-4 (4 robots, grid 2 x 2)") != std::string::npos);
    CHECK(std::filesystem::exists(dir + "/grid-2x2-8.yaml"));
    const auto second = fileLines(dir + "/grid-2x2-8/results.jsonl");
    REQUIRE(second.size() == 1);
    CHECK(nlohmann::json::parse(second.front())["planner"] == "PP");
}

TEST_CASE("bench scale refuses a budget inside a spec and --grow with --scenario", "[cli][bench]")
{
    const auto fes = runJunction("bench scale --scenario paper-3 --planners 'RADES+dRRT*:fes=3' --runs 1");
    CHECK(fes.exitCode == 2);
    CHECK(fes.err.find("'RADES+dRRT*:fes=3' sets fes; give the budget with --fes") != std::string::npos);
    const auto grow = runJunction("bench scale --grow --scenario paper-3");
    CHECK(grow.exitCode == 2);
    CHECK(grow.err.find("--grow makes its own grids") != std::string::npos);
    const auto planner = runJunction("bench scale --scenario paper-3 --planners 'NoSuchPlanner'");
    CHECK(planner.exitCode == 2);
    CHECK(planner.err.find("--planners:") != std::string::npos);
}
