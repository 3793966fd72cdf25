// `junction bench optimizers` through the study runner: records in a folder, resumed when re-run,
// the same tables whether the runs come from this invocation, an earlier one or a temporary folder.
#include "CommandRunner.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

using junction::test::runJunction;
using junction::test::slurp;

namespace
{
    const std::string kBench = "bench optimizers --dims 2 --seeds 3 --fes 150 --optimizers derand,rades:F=0.5,CR=0.9";

    /** The Markdown without what depends on the machine: its first line (command, wall time, runs
        already recorded) and the summary's CPU time column (its rows are the only 4-column ones). */
    std::string tables(const std::string &md)
    {
        std::istringstream in(md.substr(md.find('\n') + 1));
        std::string out;
        for (std::string line; std::getline(in, line);)
        {
            if (std::count(line.begin(), line.end(), '|') == 5)
                line = line.substr(0, line.rfind('|', line.size() - 2));
            out += line + "\n";
        }
        return out;
    }
} // namespace

TEST_CASE("bench runs as a resumable study and renders its tables from the records", "[cli][bench]")
{
    const std::string dir = std::string(JUNCTION_BINARY_DIR) + "/tests/cli-bench";
    std::filesystem::remove_all(dir);
    const auto fresh = runJunction(kBench + " --jobs 2 --results " + dir + "/records");
    REQUIRE(fresh.exitCode == 0);
    CHECK(fresh.out.find("### sphere, D = 2, 150 evaluations") != std::string::npos);
    CHECK(fresh.out.find("| derand |") != std::string::npos);
    CHECK(fresh.out.find("| rades:F=0.5,CR=0.9 |") != std::string::npos);
    CHECK(fresh.out.find("| random-search | ") != std::string::npos);
    CHECK(fresh.out.find("already recorded") == std::string::npos);

    // 6 functions x 3 optimizers x 3 runs, run k with optimizer seed k on instance k.
    const std::string results = dir + "/records/results.jsonl";
    const auto records = junction::test::fileLines(results);
    REQUIRE(records.size() == 54);
    for (const auto &line : records)
    {
        const auto j = nlohmann::json::parse(line);
        CHECK(j["seed"] == j["run"].get<std::size_t>() + 1);
        CHECK(j["budget"] == 150);
        CHECK(j["cpu_time"].is_number());
    }
    const auto manifest = nlohmann::json::parse(slurp(dir + "/records/study.json"));
    CHECK(manifest["seeding"] == "run-index");
    CHECK(manifest["instance_parameter"] == "instance");

    // Re-run with every record present: nothing runs, the tables are the same.
    const auto again = runJunction(kBench + " --results " + dir + "/records");
    REQUIRE(again.exitCode == 0);
    CHECK(again.out.find("54 of the 54 runs were already recorded") != std::string::npos);
    CHECK(tables(again.out) == tables(fresh.out));
    CHECK(junction::test::fileLines(results).size() == 54);

    // A bench stopped after 20 runs (and half a line) finishes the rest with the same tables.
    std::string kept;
    for (std::size_t i = 0; i < 20; ++i)
        kept += records[i] + "\n";
    kept += records[20].substr(0, 30);
    std::ofstream(results, std::ios::trunc) << kept;
    const auto resumed = runJunction(kBench + " --jobs 2 --results " + dir + "/records");
    REQUIRE(resumed.exitCode == 0);
    CHECK(resumed.out.find("20 of the 54 runs were already recorded") != std::string::npos);
    CHECK(tables(resumed.out) == tables(fresh.out));
    CHECK(junction::test::fileLines(results).size() == 54);

    // Without --results the records go to a temporary folder; the tables do not change.
    const auto temporary = runJunction(kBench);
    REQUIRE(temporary.exitCode == 0);
    CHECK(tables(temporary.out) == tables(fresh.out));

    // Other options on the same folder are refused rather than mixed in.
    const auto other =
        runJunction("bench optimizers --dims 2 --seeds 3 --fes 200 --optimizers derand --results " + dir + "/records");
    CHECK(other.exitCode == 1);
    CHECK(other.err.find("another seed or budget") != std::string::npos);
}
