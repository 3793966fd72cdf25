#include "CommandRunner.h"
#include "StudyTesting.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/study/StudyRunner.h"
#include "junction/optimizers/Builtins.h"
#include "junction/problems/Builtins.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <map>

using namespace junction;
using namespace junction::test;

namespace
{
    struct Registries
    {
        Registry<Problem> problems{"problem"};
        Registry<Optimizer> optimizers{"optimizer"};
        Registries()
        {
            registerBuiltinProblems(problems);
            registerBuiltinOptimizers(optimizers);
            registerProbes(problems, optimizers);
        }
    };

    StudyDefinition study(const std::string &body)
    {
        return parseStudy(body, "t.yaml", {});
    }

    const std::string kStudy = "problems: ['sphere:dim=4', 'probe:dim=3,safety=none', 'probe:dim=2,safety=basic']\n"
                               "optimizers: [random-search, {label: shrunk, spec: 'probe-search:shrink=0.2'}]\n"
                               "runs: 4\nbudget: 60\nseed: 5\n";

    StudySummary run(const Registries &r, const StudyDefinition &s, const std::string &folder, std::size_t jobs)
    {
        StudyRunOptions options;
        options.jobs = jobs;
        options.output = folder;
        return runStudy(s, r.problems, r.optimizers, options);
    }
} // namespace

TEST_CASE("a study writes one complete record per cell", "[studies][runner]")
{
    Registries r;
    ScratchDir dir("runner");
    const auto s = study(kStudy);
    const StudySummary summary = run(r, s, dir.file("out"), 1);
    CHECK(summary.cells == 24);
    CHECK(summary.completed == 24);
    CHECK(summary.skipped == 0);
    const auto records = readResults(summary.resultsPath).records;
    REQUIRE(records.size() == 24);
    const auto cells = studyCells(s);
    for (std::size_t i = 0; i < records.size(); ++i)
    {
        const RunRecord &rec = records[i];
        CHECK(rec.problem == s.problems[cells[i].problem].key); // one job: cell order
        CHECK(rec.run == cells[i].run);
        CHECK(rec.seed == cells[i].seed);
        CHECK(rec.problemSeed == cells[i].problemSeed);
        CHECK(rec.budget == 60);
        CHECK(rec.evaluations == 60);
        const std::map<std::string, std::size_t> dimension{
            {"sphere:dim=4", 4}, {"probe:dim=3,safety=none", 3}, {"probe:dim=2,safety=basic", 2}};
        CHECK(rec.bestX.size() == dimension.at(rec.problem));
        CHECK(rec.trace().size() == 60);
        CHECK(rec.trace().back() == rec.bestCost);
        CHECK(rec.wallTime >= 0.0);
    }
    CHECK(records[1].optimizer == "shrunk");
    CHECK(records[1].spec == "probe-search:shrink=0.2,stop_after=0");
    CHECK(records[2].metrics.count("max_abs") == 1); // the probe's metric of its best evaluation

    const StudyManifest m = readManifest(studyManifestPath(dir.file("out")));
    CHECK(m.problems.size() == 3);
    REQUIRE(m.optimizers.size() == 2);
    CHECK(m.optimizers[1].canonical == "probe-search:shrink=0.2,stop_after=0");
    CHECK(m.runs == 4);
}

TEST_CASE("results do not depend on the number of jobs, problems are never shared across threads", "[studies][runner]")
{
    Registries r;
    ScratchDir dir("jobs");
    const auto s = study(kStudy);
    ProbeProblem::overlaps = 0;
    run(r, s, dir.file("one"), 1);
    run(r, s, dir.file("two"), 2);
    run(r, s, dir.file("four"), 4);
    CHECK(ProbeProblem::overlaps == 0);
    const auto one = canonicalRecords(resultsFilePath(dir.file("one")));
    CHECK(one.size() == 24);
    CHECK(canonicalRecords(resultsFilePath(dir.file("two"))) == one);
    CHECK(canonicalRecords(resultsFilePath(dir.file("four"))) == one);
}

TEST_CASE("a restarted study skips finished runs and repairs a cut last line", "[studies][runner]")
{
    Registries r;
    ScratchDir dir("resume");
    const auto s = study(kStudy);
    run(r, s, dir.file("full"), 1);
    const auto expected = canonicalRecords(resultsFilePath(dir.file("full")));

    // Keep 10 complete records and half of the 11th, as a kill during a write would leave them.
    const std::string path = resultsFilePath(dir.file("part"));
    const auto all = junction::test::fileLines(resultsFilePath(dir.file("full")));
    std::string text;
    for (std::size_t i = 0; i < 10; ++i)
        text += all[i] + "\n";
    text += all[10].substr(0, all[10].size() / 3);
    writeFileAtomically(path, text);

    const StudySummary resumed = run(r, s, dir.file("part"), 2);
    CHECK(resumed.repaired);
    CHECK(resumed.skipped == 10);
    CHECK(resumed.completed == 14);
    CHECK(canonicalRecords(path) == expected);
    CHECK(junction::test::fileLines(path).size() == 24);

    const StudySummary again = run(r, s, dir.file("part"), 2);
    CHECK(again.completed == 0);
    CHECK(again.skipped == 24);
    CHECK(junction::test::fileLines(path).size() == 24);
}

TEST_CASE("more runs extend a study, a changed study is refused", "[studies][runner]")
{
    Registries r;
    ScratchDir dir("extend");
    const std::string base = "problems: [sphere]\noptimizers: ['probe-search:shrink=0.5']\nbudget: 20\nseed: 3\n";
    run(r, study(base + "runs: 2\n"), dir.file("out"), 1);
    const StudySummary more = run(r, study(base + "runs: 5\n"), dir.file("out"), 1);
    CHECK(more.skipped == 2);
    CHECK(more.completed == 3);

    ScratchDir fresh("extend-fresh");
    run(r, study(base + "runs: 5\n"), fresh.file("out"), 1);
    CHECK(canonicalRecords(resultsFilePath(dir.file("out"))) == canonicalRecords(resultsFilePath(fresh.file("out"))));

    CHECK_THROWS_WITH(run(r, study(base + "runs: 1\n"), dir.file("out"), 1),
                      Catch::Contains("is not a cell of t.yaml"));
    CHECK_THROWS_WITH(
        run(r, study("problems: [sphere]\noptimizers: ['probe-search:shrink=0.5']\nbudget: 30\nseed: 3\nruns: 5\n"),
            dir.file("out"), 1),
        Catch::Contains("another seed or budget"));
    CHECK_THROWS_WITH(run(r,
                          study("problems: [sphere]\noptimizers: [{label: probe-search, spec: probe-search}]\n"
                                "budget: 20\nseed: 3\nruns: 5\n"),
                          dir.file("out"), 1),
                      Catch::Contains("was made with 'probe-search:shrink=0.5,stop_after=0'"));
}

TEST_CASE("a failing run stops the study with its cell named and keeps finished runs", "[studies][runner]")
{
    Registries r;
    ScratchDir dir("fail");
    // Each worker has its own instance; the instance fails on its 100th evaluation, i.e. in run 2.
    const auto s = study("problems: ['probe:fail_after=100']\noptimizers: [random-search]\nruns: 4\nbudget: 40\n");
    CHECK_THROWS_WITH(run(r, s, dir.file("out"), 1),
                      Catch::Contains("problem 'probe:fail_after=100', optimizer 'random-search', run 2 failed: "
                                      "probe failure as requested") &&
                          Catch::Contains("2 runs of this invocation are saved"));
    CHECK(readResults(resultsFilePath(dir.file("out"))).records.size() == 2);
}

TEST_CASE("an optimizer that stops early is recorded with its evaluations", "[studies][runner]")
{
    Registries r;
    ScratchDir dir("early");
    const auto s = study("problems: [sphere]\noptimizers: ['probe-search:stop_after=7']\nruns: 2\nbudget: 50\n");
    std::size_t lastDone = 0, lastTotal = 0;
    StudyRunOptions options;
    options.output = dir.file("out");
    options.progress = [&](const StudyProgress &p)
    {
        lastDone = p.workDone;
        lastTotal = p.workTotal;
    };
    runStudy(s, r.problems, r.optimizers, options);
    const auto records = readResults(resultsFilePath(dir.file("out"))).records;
    REQUIRE(records.size() == 2);
    CHECK(records[0].evaluations == 7);
    CHECK(records[0].trace().size() == 7);
    CHECK(lastTotal == 100);
    CHECK(lastDone == 100); // progress counts the unused budget as done
}
