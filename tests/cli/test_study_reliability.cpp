// A way forward from damage and crash-isolated studies (issue 15, repros 5 and 6).
#include "CommandRunner.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

using Catch::Contains;
using junction::test::fileLines;
using junction::test::runJunction;
using junction::test::scratchFolder;

namespace
{
    std::string writeStudy(const std::string &dir, const std::string &optimizers)
    {
        const std::string path = dir + "/study.yaml";
        std::ofstream(path) << "name: small\nproblems: ['sphere:dim=2']\noptimizers: [" << optimizers
                            << "]\nruns: 2\nbudget: 20\n";
        return path;
    }
} // namespace

TEST_CASE("study reliability: --isolate records a segfaulting optimizer's runs as failures and goes on", "[cli]")
{
    const std::string dir = scratchFolder("cli-isolate");
    const std::string study = writeStudy(dir, "random-search, bad.segv");
    const auto r =
        runJunction(std::string("--plugin ") + TEST_PLUGIN_SEGV + " study " + study + " -o " + dir + "/out --isolate");
    CHECK(r.exitCode == 1);
    CHECK_THAT(r.err,
               Contains("2 of 4 runs died") &&
                   Contains("signal 11 (Segmentation fault) in problem 'sphere:dim=2', optimizer 'bad.segv', run 0"));
    CHECK(fileLines(dir + "/out/results.jsonl").size() == 2); // random-search's runs are saved
    CHECK(fileLines(dir + "/out/failures.jsonl").size() == 2);
    // Without --isolate the crash takes the process down, named by the handler; the records stay.
    const std::string plain = scratchFolder("cli-isolate-plain");
    const auto p =
        runJunction(std::string("--plugin ") + TEST_PLUGIN_SEGV + " study " + study + " -o " + plain + "/out");
    CHECK(p.exitCode == 128 + 11);
    CHECK_THAT(p.err, Contains("fatal signal 11 (Segmentation fault) while running problem 'sphere:dim=2', "
                               "optimizer 'bad.segv', run 0"));
}

TEST_CASE("study reliability: --repair moves unreadable and unfit lines aside, report leaves them out", "[cli]")
{
    const std::string dir = scratchFolder("cli-repair");
    const std::string study = writeStudy(dir, "random-search");
    REQUIRE(runJunction("study " + study + " -o " + dir + "/out").exitCode == 0);
    const std::string results = dir + "/out/results.jsonl";
    std::vector<std::string> lines = fileLines(results);
    REQUIRE(lines.size() == 2);
    // A corrupt line in the middle and a duplicate of run 0 whose best_x has the wrong length.
    std::string wrongX = lines[0];
    wrongX.replace(wrongX.find("\"best_x\":["), 10, "\"best_x\":[1,");
    {
        std::ofstream out(results);
        out << lines[0] << "\n{\"problem\": broken\n" << lines[1] << "\n" << wrongX << "\n";
    }
    const auto blocked = runJunction("study " + study + " -o " + dir + "/out");
    CHECK(blocked.exitCode == 1);
    CHECK_THAT(blocked.err, Contains("results.jsonl:2") && Contains("study --repair"));

    const auto report = runJunction("report " + dir + "/out");
    CHECK(report.exitCode == 0);
    CHECK_THAT(report.err, Contains("report: left out " + results + ":2: not a JSON record"));
    CHECK_THAT(report.err, Contains("has a best_x of 3 values where the problem's other runs have 2"));

    const auto repair = runJunction("study " + study + " -o " + dir + "/out --repair");
    CHECK(repair.exitCode == 0);
    CHECK_THAT(repair.out, Contains("2 lines moved to " + dir + "/out/results.rejected.jsonl, 2 records kept"));
    CHECK(fileLines(results) == std::vector<std::string>{lines[0], lines[1]});
    CHECK(fileLines(dir + "/out/results.rejected.jsonl").size() == 2);
    const auto resumed = runJunction("study " + study + " -o " + dir + "/out");
    CHECK(resumed.exitCode == 0);
    CHECK_THAT(resumed.out, Contains("0 runs done") && Contains("2 were already in the results"));
}
