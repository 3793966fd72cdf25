#include "CommandRunner.h"

#include <catch2/catch.hpp>
#include <filesystem>

using junction::test::runJunction;
using junction::test::slurp;

TEST_CASE("junction compare runs RADES+dRRT* and prioritized planning on paper-1 and writes log, CSV and report",
          "[cli][compare]")
{
    const std::string dir = std::string(JUNCTION_BINARY_DIR) + "/test-output/compare-command";
    std::filesystem::remove_all(dir);
    const auto r =
        runJunction("compare --scenario paper-1 --planners 'RADES+dRRT*:fes=20,PP' --time 2 --runs 1 --out " + dir);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    const std::string csv = slurp(dir + "/runs.csv");
    CHECK(csv.find("paper-1,2,RADES+dRRT*:fes=20,0,Exact solution,1,1,") != std::string::npos);
    CHECK(csv.find("paper-1,2,PP,0,Exact solution,1,1,") != std::string::npos);
    const std::string log = slurp(dir + "/paper-1.log");
    CHECK(log.find("geometric_RADES+dRRT*:fes=20") != std::string::npos);
    CHECK(log.find("validated BOOLEAN") != std::string::npos);
    const std::string report = slurp(dir + "/report.md");
    CHECK(report.find("| RADES+dRRT*:fes=20 | 1/1 |") != std::string::npos);
    CHECK(report.find("junction compare --scenario paper-1") != std::string::npos);
    CHECK(r.out.find("# Junction against OMPL") != std::string::npos);
    CHECK(slurp(dir + "/results.jsonl").find("\"kind\":\"compare\"") != std::string::npos);
    CHECK(std::filesystem::exists(dir + "/compare.json"));
}

TEST_CASE("junction compare rejects unknown planners and missing options with a clear message", "[cli][compare]")
{
    const auto unknown = runJunction("compare --scenario paper-1 --planners RRTstr --out /tmp/unused-junction-compare");
    CHECK(unknown.exitCode == 1);
    CHECK(unknown.err.find("unknown planner 'RRTstr'") != std::string::npos);
    const auto noOut = runJunction("compare --scenario paper-1");
    CHECK(noOut.exitCode == 2); // a usage error
    CHECK(noOut.err.find("--out is required") != std::string::npos);
    const auto list = runJunction("compare --list-planners");
    CHECK(list.exitCode == 0);
    CHECK(list.out.find("RADES+dRRT*") != std::string::npos);
    CHECK(list.out.find("BITstar") != std::string::npos);
}
