// Reliability of the CLI against misbehaving plugins and degenerate runs (issue 15, repros 6 and 7).
#include "CommandRunner.h"

#include <catch2/catch.hpp>
#include <csignal>
#include <nlohmann/json.hpp>

using Catch::Contains;
using junction::test::runJunction;

TEST_CASE("reliability: a run without any evaluation is reported as no evaluation, with a null cost", "[cli]")
{
    const std::string json = std::string(JUNCTION_BINARY_DIR) + "/tests/cli-zero.json";
    const auto r = runJunction(std::string("--plugin ") + TEST_PLUGIN_ZERO +
                               " optimize --problem sphere --optimizer test.zero --json " + json);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.out, Contains("evaluations  0 / 1000") && Contains("best f       no evaluation"));
    CHECK_THAT(r.out, !Contains("best f       0"));
    const auto j = nlohmann::json::parse(junction::test::slurp(json));
    CHECK(j["best_cost"].is_null());
    CHECK(j["evaluations"] == 0);
}

TEST_CASE("reliability: a plugin that segfaults while it loads is named, in list and optimize", "[cli]")
{
    for (const char *command : {"list optimizers", "optimize --problem sphere"})
    {
        const auto r = runJunction(std::string("--plugin ") + TEST_PLUGIN_SEGVLOAD + " " + command);
        CHECK(r.exitCode == 128 + SIGSEGV); // the signal is re-raised: the exit status stays honest
        CHECK_THAT(r.err, Contains("junction: fatal signal 11 (Segmentation fault) while loading plugin '") &&
                              Contains(TEST_PLUGIN_SEGVLOAD));
    }
}

TEST_CASE("reliability: an optimizer that segfaults or aborts is named with the loaded plugins", "[cli]")
{
    struct Case
    {
        const char *plugin;
        const char *optimizer;
        int signal;
        const char *name;
    };
    for (const Case &c : {Case{TEST_PLUGIN_SEGV, "bad.segv", SIGSEGV, "(Segmentation fault)"},
                          Case{TEST_PLUGIN_ABORT, "bad.abort", SIGABRT, "(Aborted)"}})
    {
        const auto r =
            runJunction(std::string("--plugin ") + c.plugin + " optimize --problem sphere --optimizer " + c.optimizer);
        CHECK(r.exitCode == 128 + c.signal);
        CHECK_THAT(r.err,
                   Contains(c.name) &&
                       Contains(std::string("while running optimizer '") + c.optimizer + "' on problem 'sphere") &&
                       Contains(std::string("(plugins loaded: ") + c.plugin + ")"));
    }
}

TEST_CASE("reliability: a planner that throws inside compare is a crashed run with the message, compare goes on",
          "[cli]")
{
    // Before: "terminate called without an active exception" (the exception left solve() inside
    // OMPL's Benchmark, past its joinable progress thread), and no output at all.
    const std::string dir = junction::test::scratchFolder("cli-compare-throwing");
    const auto r = runJunction(std::string("--plugin ") + TEST_PLUGIN_THROWING +
                               " compare --scenario paper-1 --planners 'RADES+dRRT*:optimizer=bad.throw,fes=5,PP' "
                               "--time 2 --runs 1 --out " +
                               dir);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.err, !Contains("terminate called"));
    const std::string csv = junction::test::slurp(dir + "/runs.csv");
    CHECK_THAT(csv, Contains("Crash") && Contains("crashed: bad.throw: the search failed on purpose"));
    const std::vector<std::string> lines = junction::test::fileLines(dir + "/results.jsonl");
    REQUIRE(lines.size() == 2);
    CHECK(nlohmann::json::parse(lines[1])["validated"] == true); // PP ran after the crash
}
