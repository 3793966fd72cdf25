// --time-limit on solve, study (per run) and compare: each ends cleanly with what was found, marked as
// stopped by the limit (issue 15; docs/reliability.md).
#include "CommandRunner.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

using Catch::Contains;
using junction::test::fileLines;
using junction::test::runJunction;
using junction::test::scratchFolder;
using junction::test::slurp;

TEST_CASE("time limit: solve stops the search and writes the best plan so far, marked as stopped", "[cli]")
{
    const std::string dir = scratchFolder("cli-time-limit-solve");
    // 100000 evaluations of paper-1 take minutes; the limit ends the search after half a second.
    const auto r = runJunction("solve --scenario paper-1 --fes 100000 --time-limit 0.5 --out " + dir);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.out, Contains("/ 100000 (stopped by --time-limit 0.5 s)"));
    const auto summary = nlohmann::json::parse(slurp(dir + "/summary.json"));
    CHECK(summary["stopped"] == "time_limit");
    CHECK(summary["time_limit"] == 0.5);
    CHECK(summary["evaluations"].get<std::size_t>() < 100000);
    CHECK(summary["wall_time"].get<double>() < 5.0);
    const auto solution = nlohmann::json::parse(slurp(dir + "/solution.json"));
    CHECK(solution["stopped"] == "time_limit");
    CHECK(runJunction("validate " + dir + "/solution.json").exitCode == 0);
    // A limit that is not a positive number is a usage error.
    CHECK(runJunction("solve --scenario paper-1 --time-limit 0 --out " + dir).exitCode == 2);
}

TEST_CASE("time limit: study ends each run at the limit and records it as stopped", "[cli]")
{
    const std::string dir = scratchFolder("cli-time-limit-study");
    const std::string study = dir + "/study.yaml";
    // A budget that random search needs minutes for: each run is ended by the 0.2 s limit.
    std::ofstream(study) << "name: long\nproblems: ['sphere:dim=2']\noptimizers: [random-search]\nruns: 2\n"
                            "budget: 1000000000\n";
    const auto r = runJunction("study " + study + " -o " + dir + "/out --time-limit 0.2");
    REQUIRE(r.exitCode == 0);
    const std::vector<std::string> lines = fileLines(dir + "/out/results.jsonl");
    REQUIRE(lines.size() == 2);
    for (const std::string &line : lines)
    {
        const auto record = nlohmann::json::parse(line);
        CHECK(record["stopped"] == "time_limit");
        CHECK(record["evaluations"].get<std::size_t>() > 0);
        CHECK(record["evaluations"].get<std::size_t>() < 1000000000);
        CHECK(record["best_cost"].is_number());
        CHECK(record["wall_time"].get<double>() < 2.0);
    }
    CHECK(runJunction("report " + dir + "/out").exitCode == 0);
}

TEST_CASE("time limit: compare starts a run only when it fits, reports what was made, and resumes", "[cli]")
{
    const std::string dir = scratchFolder("cli-time-limit-compare");
    const std::string common = "compare --scenario paper-1 --planners RRTstar --time 0.3 --runs 4 --out " + dir;
    // RRT* uses its whole 0.3 s: within 0.7 s at most two runs can start, so two or more are left.
    const auto r = runJunction(common + " --time-limit 0.7");
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.out, Contains("stopped by --time-limit 0.7 s: ") && Contains(" of 4 runs not started"));
    const std::size_t made = fileLines(dir + "/results.jsonl").size();
    CHECK(made >= 1);
    CHECK(made <= 2);
    CHECK_THAT(slurp(dir + "/report.md"), Contains("**Incomplete:** " + std::to_string(made) + " of 4 runs"));
    // The same command without the limit adds the others.
    const auto rest = runJunction(common);
    REQUIRE(rest.exitCode == 0);
    CHECK(fileLines(dir + "/results.jsonl").size() == 4);
    CHECK_THAT(slurp(dir + "/report.md"), !Contains("Incomplete"));
    // A limit shorter than one run is a usage error.
    const auto shorter = runJunction(common + " --time-limit 0.1");
    CHECK(shorter.exitCode == 2);
    CHECK_THAT(shorter.err, Contains("--time-limit 0.1 is shorter than one run (--time 0.3)"));
}
