// The report rendered by the library function from a study run in-process (no junction binary).
#include "StudyTesting.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/study/Report.h"
#include "junction/framework/study/StudyRunner.h"
#include "junction/optimizers/Builtins.h"
#include "junction/problems/Builtins.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <catch2/catch.hpp>
#include <filesystem>

using namespace junction;
using namespace junction::test;

TEST_CASE("writeReport renders a report folder from a results folder, with a caller's extra section",
          "[studies][report]")
{
    Registry<Problem> problems{"problem"};
    Registry<Optimizer> optimizers{"optimizer"};
    registerBuiltinProblems(problems);
    registerBuiltinOptimizers(optimizers);
    ScratchDir dir("report-library");
    const StudyDefinition study = parseStudy("name: tiny\nproblems: ['sphere:dim=3', 'ackley:dim=2']\n"
                                             "optimizers: [{label: RADES, name: rades}, random-search]\n"
                                             "runs: 6\nbudget: 300\nseed: 11\n",
                                             "tiny.yaml", {});
    StudyRunOptions run;
    run.output = dir.file("results");
    run.jobs = 2;
    REQUIRE(runStudy(study, problems, optimizers, run).completed == 24);

    ReportOptions options;
    options.results = dir.file("results");
    options.command = "test";
    std::vector<std::size_t> sections;
    options.problemSection = [&](const std::string &folder, const ResultsSet &results, std::size_t problem)
    {
        CHECK(folder == dir.file("results/report"));
        CHECK(results.records == 24);
        sections.push_back(problem);
        return "Extra section of problem " + std::to_string(problem + 1) + ".\n\n";
    };
    const std::string path = writeReport(options);
    CHECK(path == dir.file("results/report/report.md"));
    CHECK(sections == std::vector<std::size_t>{0, 1});

    const std::string md = readFile(path);
    CHECK(contains(md, "# Study report: tiny"));
    CHECK(contains(md, "| records | 24 of 24 |"));
    CHECK(contains(md, "Made with `test` by Junction"));
    // The ranking table lists each optimizer, RADES first: it is separated from random search on the
    // sphere in every run (exact p = 2 / C(12,6)); on ackley-2 six runs need not tell them apart.
    CHECK(contains(md, "| 1 | RADES | "));
    CHECK(contains(md, "| 2 | random-search | "));
    CHECK(contains(md, "| RADES | · | + |"));
    CHECK(contains(md, "| random-search | − | · |"));
    CHECK(contains(md, "### 1. `sphere:dim=3`"));
    CHECK(contains(md, "### 2. `ackley:dim=2`"));
    CHECK(contains(md, "Extra section of problem 2."));
    CHECK(md.find("Extra section of problem 1.") < md.find("### 2. `ackley:dim=2`"));
    for (const char *figure : {"win-tie-loss", "pairwise", "convergence-1", "convergence-2"})
        CHECK(contains(readFile(dir.file(std::string("results/report/figures/") + figure + ".svg")), "<svg"));

    // Ranked by a metric instead of the cost; an unknown metric is refused naming the known ones.
    ReportOptions byMeasure;
    byMeasure.results = dir.file("results");
    byMeasure.out = dir.file("by-measure");
    byMeasure.command = "test --measure x";
    byMeasure.measure = "no-such-metric";
    CHECK_THROWS_AS(writeReport(byMeasure), ReportError);

    ReportOptions empty;
    empty.results = dir.file("nothing");
    std::filesystem::create_directories(empty.results);
    writeFileAtomically(resultsFilePath(empty.results), "");
    CHECK_THROWS_AS(writeReport(empty), ReportError);
}

TEST_CASE("writeReport ranks by a measure of the records with --measure", "[studies][report][objective]")
{
    Registry<Problem> problems{"problem"};
    Registry<Optimizer> optimizers{"optimizer"};
    problems::registerPlanningProblems(problems);
    registerBuiltinOptimizers(optimizers);
    ScratchDir dir("report-measure");
    const StudyDefinition study =
        parseStudy("name: timed\nproblems: ['lattice:scenario=paper-1,objective=delay']\n"
                   "optimizers: [{label: RADES, name: rades}, random-search]\nruns: 3\nbudget: 20\nseed: 5\n",
                   "timed.yaml", {});
    StudyRunOptions run;
    run.output = dir.file("results");
    REQUIRE(runStudy(study, problems, optimizers, run).completed == 6);
    ReportOptions options;
    options.results = dir.file("results");
    options.out = dir.file("report");
    options.command = "test";
    options.measure = "makespan";
    const std::string md = readFile(writeReport(options));
    CHECK(contains(md, "**Ranked by the measure `makespan`**"));
    options.measure = "no-such-metric";
    CHECK_THROWS_WITH(writeReport(options), Catch::Contains("--measure no-such-metric") && Catch::Contains("makespan"));
}
