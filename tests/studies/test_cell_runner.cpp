// The generic cell runner on a client that is not an optimizer study, and the study's run-index
// seeding, instance parameter and per-problem budgets that `junction bench optimizers` relies on.
#include "CommandRunner.h"
#include "StudyTesting.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/study/CellRunner.h"
#include "junction/framework/study/StudyRunner.h"
#include "junction/optimizers/Builtins.h"
#include "junction/problems/Builtins.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <mutex>
#include <set>

using namespace junction;
using namespace junction::test;

namespace
{
    /** Cells "c0".."c<n-1>"; a record is {"cell": key, "square": i*i}. */
    CellJob squares(std::size_t n, std::set<std::size_t> &ran, std::mutex &mutex)
    {
        CellJob job;
        job.cells = n;
        job.source = "squares";
        job.key = [](std::size_t i)
        {
            std::string key = "c"; // appending, not "c" + ..., avoids a GCC 12 -Wrestrict false positive
            key += std::to_string(i);
            return key;
        };
        job.recordKey = [](const std::string &line, const std::string &)
        { return line.substr(9, line.find('"', 9) - 9); };
        job.work = [](std::size_t i) { return i + 1; };
        job.run = [&](std::size_t i, CellWorker &worker)
        {
            worker.addWork(1); // reports part of its work: the runner completes the rest
            const std::lock_guard<std::mutex> guard(mutex);
            ran.insert(i);
            return "{\"cell\":\"c" + std::to_string(i) + "\",\"square\":" + std::to_string(i * i) + "}";
        };
        return job;
    }
} // namespace

TEST_CASE("the cell runner writes one line per cell and resumes by cell key", "[studies][cells]")
{
    ScratchDir dir("cells");
    std::set<std::size_t> ran;
    std::mutex mutex;
    CellProgress last;
    CellRunOptions options;
    options.jobs = 3;
    options.progress = [&](const CellProgress &p) { last = p; };
    const std::string folder = dir.file("out");

    // A first invocation left cells 1 and 4, and half of another line.
    std::filesystem::create_directories(folder);
    writeFileAtomically(resultsFilePath(folder), "{\"cell\":\"c1\",\"square\":1}\n{\"cell\":\"c4\",\"square\":16}\n"
                                                 "{\"cell\":\"c2\",\"sq");
    const CellRunSummary summary = runCells(folder, squares(6, ran, mutex), options);
    CHECK(summary.repaired);
    CHECK(summary.cells == 6);
    CHECK(summary.skipped == 2);
    CHECK(summary.completed == 4);
    CHECK(ran == std::set<std::size_t>{0, 2, 3, 5});
    CHECK(last.cellsDone == 4);
    CHECK(last.workTotal == 1 + 3 + 4 + 6);
    CHECK(last.workDone == last.workTotal);
    const auto written = junction::test::fileLines(resultsFilePath(folder));
    CHECK(written.size() == 6);
    CHECK(std::set<std::string>(written.begin(), written.end()).count("{\"cell\":\"c5\",\"square\":25}") == 1);

    ran.clear();
    CHECK(runCells(folder, squares(6, ran, mutex), options).completed == 0);
    CHECK(ran.empty());
    CHECK_THROWS_WITH(runCells(folder, squares(3, ran, mutex), options),
                      Catch::Contains("record c4 is not a cell of squares"));
    appendLineDurably(resultsFilePath(folder), "{\"cell\":\"c0\",\"square\":0}");
    CHECK_THROWS_AS(runCells(folder, squares(6, ran, mutex), options), RunnerError);
}

TEST_CASE("run-index seeding, an instance parameter and per-problem budgets", "[studies][cells]")
{
    Registry<Problem> problems{"problem"};
    Registry<Optimizer> optimizers{"optimizer"};
    registerBuiltinProblems(problems);
    registerBuiltinOptimizers(optimizers);
    StudyDefinition study = parseStudy("problems: ['sphere:dim=2,shift=true', 'sphere:dim=3,shift=true']\n"
                                       "optimizers: [random-search]\nruns: 3\nbudget: 50\nseed: 9\n",
                                       "bench", {});
    study.seeding = StudySeeding::RunIndex;
    study.instanceParameter = "instance";
    study.problems[1].budget = 70;
    ScratchDir dir("run-index");
    StudyRunOptions options;
    options.output = dir.file("out");
    runStudy(study, problems, optimizers, options);

    for (const RunRecord &r : readResults(resultsFilePath(options.output)).records)
    {
        CHECK(r.seed == r.run + 1);
        CHECK(r.problemSeed == r.run + 1);
        CHECK(r.budget == (r.problem == "sphere:dim=3,shift=true" ? 70u : 50u));
        CHECK(r.evaluations == r.budget);
        REQUIRE(r.cpuTime);
        CHECK(*r.cpuTime >= 0.0);
        // The run's best cost is that of the same optimizer seed on instance run + 1.
        const auto problem = problems.create(parseSpec(r.problem + ",instance=" + std::to_string(r.run + 1)));
        ObservedProblem observed(*problem, r.budget);
        Rng rng(r.run + 1);
        CHECK(optimizers.create("random-search")->minimize(observed, rng).cost == r.bestCost);
    }
    const StudyManifest m = readManifest(studyManifestPath(options.output));
    CHECK(m.seeding == "run-index");
    CHECK(m.instanceParameter == "instance");
    CHECK(m.budgets == std::vector<std::size_t>{50, 70});
    // The master seed plays no part: another one finds every record still valid.
    study.seed = 10;
    CHECK(runStudy(study, problems, optimizers, options).skipped == 6);
}
