// The CLI's conventions (cli/OptionChecks.cpp): one test per defect found by a new user, each of which
// failed before the conventions were made central (cli/OptionChecks.cpp).

#include "CommandRunner.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <signal.h>
#include <thread>

using Catch::Matchers::Contains;
using junction::test::runJunction;
using junction::test::scratchFolder;

namespace
{
    std::size_t lineCount(const std::string &text)
    {
        return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    }
} // namespace

TEST_CASE("conventions: an unknown command gets 'did you mean' and exit 2", "[cli][conventions]")
{
    const auto r = runJunction("slove --scenario paper-1");
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.err, Contains("junction: error: unknown command 'slove'; did you mean 'solve'?"));
    const auto none = runJunction("");
    CHECK(none.exitCode == 2);
    CHECK_THAT(none.err, Contains("a command is required"));
    CHECK(runJunction("--help").exitCode == 0);
    CHECK(runJunction("solve --help").exitCode == 0);
    CHECK(runJunction("--version").exitCode == 0);
}

TEST_CASE("conventions: usage errors exit 2 (not CLI11's 105-109), unknown options get 'did you mean'",
          "[cli][conventions]")
{
    const auto option = runJunction("solve --scenario paper-1 --out x --seeed 3");
    CHECK(option.exitCode == 2);
    CHECK_THAT(option.err, Contains("junction solve: error: unknown option '--seeed'; did you mean '--seed'?"));
    const auto missing = runJunction("solve --scenario paper-1");
    CHECK(missing.exitCode == 2);
    CHECK_THAT(missing.err, Contains("--out is required"));
    const auto conversion = runJunction("optimize --problem sphere --fes many");
    CHECK(conversion.exitCode == 2);
    CHECK_THAT(conversion.err, Contains("--fes"));
    const auto extra = runJunction("list optimizers extra");
    CHECK(extra.exitCode == 2);
}

TEST_CASE("conventions: ranges are printed as people write them", "[cli][conventions]")
{
    const std::string dir = scratchFolder("conventions-ranges");
    std::ofstream(dir + "/s.yaml") << "problems: [sphere]\noptimizers: [random-search]\nruns: 1\nbudget: 5\n";
    const auto jobs = runJunction("study " + dir + "/s.yaml --jobs 0");
    CHECK(jobs.exitCode == 2);
    CHECK_THAT(jobs.err, Contains("--jobs: must be >= 1, got 0"));
    CHECK(jobs.err.find("1797") == std::string::npos);
    const auto compareJobs = runJunction("compare --scenario paper-1 --out " + dir + "/c --jobs 0");
    CHECK_THAT(compareJobs.err, Contains("--jobs: must be >= 1, got 0"));
    const auto time = runJunction("compare --scenario paper-1 --out " + dir + "/c --time 0");
    CHECK(time.exitCode == 2);
    CHECK_THAT(time.err, Contains("--time: must be > 0, got 0"));
    const auto snapshots = runJunction("solve --scenario paper-1 --out " + dir + "/o --snapshots 100");
    CHECK_THAT(snapshots.err, Contains("--snapshots: must be between 2 and 64, got 100"));
    const auto alpha = runJunction("report " + dir + " --alpha 0.9");
    CHECK_THAT(alpha.err, Contains("--alpha: must be between 1e-06 and 0.5, got 0.9"));
}

TEST_CASE("conventions: negative seeds are refused, not wrapped to 2^64-1", "[cli][conventions]")
{
    const std::string dir = scratchFolder("conventions-seed");
    for (const std::string &command : {std::string("optimize --problem sphere --fes 5 --seed -1"),
                                       "solve --scenario paper-1 --fes 2 --out " + dir + " --seed -1",
                                       "compare --scenario paper-1 --out " + dir + " --seed -1"})
    {
        INFO(command);
        const auto r = runJunction(command);
        CHECK(r.exitCode == 2);
        CHECK_THAT(r.err, Contains("--seed: must be >= 0, got -1"));
    }
}

TEST_CASE("conventions: an option given both on the command line and in --problem is an error", "[cli][conventions]")
{
    const std::string dir = scratchFolder("conventions-twice");
    const auto r = runJunction("solve --scenario paper-2 --problem scenario=paper-3 --fes 2 --out " + dir + "/o");
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.err, Contains("--problem scenario=paper-3 and --scenario both set the scenario; give it once"));
    CHECK_FALSE(std::filesystem::exists(dir + "/o"));
    const auto bench = runJunction("bench-eval --scenario paper-1 --problem scenario=paper-3 --evaluations 1");
    CHECK(bench.exitCode == 2);
    CHECK_THAT(bench.err, Contains("give it once"));
}

TEST_CASE("conventions: output paths are checked before any work, the message names the option", "[cli][conventions]")
{
    const std::string dir = scratchFolder("conventions-outputs");
    std::ofstream(dir + "/file") << "not a folder\n";
    struct Case
    {
        std::string command, option;
    };
    for (const Case &c :
         std::vector<Case>{{"solve --scenario paper-2 --fes 300 --out /proc/x", "--out"},
                           {"solve --scenario paper-2 --fes 300 --out " + dir + "/file/sub", "--out"},
                           {"compare --scenario paper-2 --time 5 --out /proc/x", "--out"},
                           {"optimize --problem sphere --fes 100000 --json /proc/x/result.json", "--json"},
                           {"bench-eval --scenario paper-1 --evaluations 50 --json /proc/x/t.json", "--json"},
                           {"scenario paper-1 --svg /proc/x/a.svg", "--svg"}})
    {
        INFO(c.command);
        const auto started = std::chrono::steady_clock::now();
        const auto r = runJunction(c.command);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        CHECK(r.exitCode == 2);
        CHECK_THAT(r.err, Contains(c.option + ": cannot create the folder"));
        CHECK(r.out.empty()); // refused before any work
        CHECK(seconds < 2.0);
    }
    // A good path is not created by the check itself: a run that fails later leaves nothing behind.
    const auto unknown = runJunction("solve --scenario no-such --out " + dir + "/fresh");
    CHECK(unknown.exitCode == 1);
    CHECK_FALSE(std::filesystem::exists(dir + "/fresh"));
}

TEST_CASE("conventions: with stderr not a terminal, progress is one line per 10%", "[cli][conventions]")
{
    const auto r = runJunction("optimize --problem sphere:dim=2 --optimizer random-search --fes 20000");
    REQUIRE(r.exitCode == 0);
    std::size_t lines = 0;
    for (std::size_t at = r.err.find("optimize: "); at != std::string::npos; at = r.err.find("optimize: ", at + 1))
        ++lines;
    CHECK(lines >= 9);
    CHECK(lines <= 11);
    CHECK_THAT(r.err, Contains("100% (20000/20000)"));
    CHECK(r.err.find('\r') == std::string::npos);
    CHECK(lineCount(r.err) == lines);
}

TEST_CASE("conventions: --plugin is accepted after the subcommand too", "[cli][conventions]")
{
    const auto before = runJunction(std::string("--plugin ") + TEST_PLUGIN_GOOD + " list optimizers");
    const auto after = runJunction(std::string("list optimizers --plugin ") + TEST_PLUGIN_GOOD);
    INFO(after.err);
    REQUIRE(after.exitCode == 0);
    CHECK_THAT(after.out, Contains("test.centre"));
    CHECK(after.out == before.out);
}

TEST_CASE("conventions: Ctrl-C on a study says how many runs are saved and exits 130", "[cli][conventions]")
{
    const std::string dir = scratchFolder("conventions-sigint");
    const std::string study = dir + "/s.yaml";
    std::ofstream(study) << "problems: [lattice:scenario=paper-1]\noptimizers: [random-search]\nruns: 40\n"
                            "budget: 20\n";
    const std::string err = dir + "/err.txt";
    const pid_t pid = junction::test::spawnJunction({"study", study, "-o", dir + "/out"}, err);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (junction::test::fileLines(dir + "/out/results.jsonl").empty() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ::kill(pid, SIGINT);
    CHECK(junction::test::waitExit(pid) == 130);
    const std::string message = junction::test::slurp(err);
    CHECK_THAT(message, Contains(" runs saved in " + dir + "/out; run the same command to resume"));
    const std::size_t saved = junction::test::fileLines(dir + "/out/results.jsonl").size();
    CHECK(saved < 40);
    // The same command resumes and completes.
    const auto resumed = runJunction("study " + study + " -o " + dir + "/out");
    CHECK(resumed.exitCode == 0);
    CHECK(junction::test::fileLines(dir + "/out/results.jsonl").size() == 40);
}
