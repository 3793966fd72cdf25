// The report's numbers on hand-made records whose verdicts are known in advance.
#include "StudyTesting.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/study/ResultsAnalysis.h"
#include "junction/framework/study/StudyRunner.h"

#include <catch2/catch.hpp>

using namespace junction;
using namespace junction::test;

namespace
{
    RunRecord record(const std::string &problem, const std::string &optimizer, std::size_t run,
                     std::vector<double> trace)
    {
        RunRecord r;
        r.problem = problem;
        r.optimizer = optimizer;
        r.spec = optimizer;
        r.run = run;
        r.budget = trace.size();
        r.evaluations = trace.size();
        r.bestCost = trace.back();
        r.feasible = r.bestCost < 100.0;
        r.improvements = RunRecord::compress(trace);
        return r;
    }

    /** Optimizer A ends at 1..10, B at 11..20 (completely separated: A better), C ties B's values
        on problem p1 and equals A's on p2. */
    std::string writeResults(const ScratchDir &dir)
    {
        std::string lines;
        for (std::size_t run = 0; run < 10; ++run)
        {
            const double a = 1.0 + double(run), b = 11.0 + double(run);
            lines += toJsonLine(record("p1", "A", run, {500.0, 50.0, a})) + "\n";
            lines += toJsonLine(record("p1", "B", run, {500.0, 60.0, b})) + "\n";
            lines += toJsonLine(record("p1", "C", run, {400.0, b, b})) + "\n";
            lines += toJsonLine(record("p2", "A", run, {500.0, a, a})) + "\n";
            lines += toJsonLine(record("p2", "B", run, {500.0, b, b})) + "\n";
            if (run < 7)
                lines += toJsonLine(record("p2", "C", run, {700.0, 300.0, a})) + "\n";
        }
        writeFileAtomically(dir.file("results.jsonl"), lines);
        return dir.path().string();
    }
} // namespace

TEST_CASE("analysis: summaries, pairwise verdicts, win/tie/loss and ranking", "[studies][analysis]")
{
    ScratchDir dir("analysis");
    const ResultsSet set = loadResultsSet(writeResults(dir));
    CHECK_FALSE(set.manifest);
    CHECK(set.problems == std::vector<std::string>{"p1", "p2"});
    CHECK(set.optimizers == std::vector<std::string>{"A", "B", "C"});
    CHECK(set.records == 57);
    CHECK(set.budget == 3);

    const StudyAnalysis a = analyzeResults(set);
    const CellSummary &a1 = a.cells[0][0];
    CHECK(a1.runs == 10);
    CHECK(a1.median == 5.5);
    CHECK(a1.q1 == Approx(3.25));
    CHECK(a1.q3 == Approx(7.75));
    CHECK(a1.best == 1.0);
    CHECK(a1.feasibleRate == 1.0);
    CHECK(a.cells[1][2].runs == 7);

    // Complete separation of 10 and 10: exact p = 2 / C(20,10) = 1.0825e-5.
    using stats::Outcome;
    CHECK(a.pairwise[0].pValue[0][1] == Approx(2.0 / 184756.0));
    CHECK(a.pairwise[0].outcome[0][1] == Outcome::Better);
    CHECK(a.pairwise[0].outcome[1][0] == Outcome::Worse);
    CHECK(a.pairwise[0].pBetter[0][1] == 1.0);
    CHECK(a.pairwise[0].outcome[1][2] == Outcome::Equal); // identical samples
    CHECK(a.pairwise[0].pValue[1][2] == 1.0);
    CHECK(a.pairwise[1].outcome[0][2] == Outcome::Equal); // C's 7 runs equal A's first 7
    CHECK(a.pairwise[1].outcome[2][1] == Outcome::Better);

    // A: beats B and C on p1, B on p2, ties C on p2 -> 3 wins, 1 tie.
    CHECK(a.totals[0].wins == 3);
    CHECK(a.totals[0].ties == 1);
    CHECK(a.totals[0].losses == 0);
    CHECK(a.totals[1].wins == 0);
    CHECK(a.totals[1].ties == 1);
    CHECK(a.totals[1].losses == 3);
    CHECK(a.order == std::vector<std::size_t>{0, 2, 1});

    // Median traces: after one evaluation A is at 500, after two at 50 (p1).
    const ConvergenceBand &band = a.convergence[0][0];
    CHECK(band.evaluations == std::vector<std::size_t>{1, 2, 3});
    CHECK(band.median == std::vector<double>{500.0, 50.0, 5.5});

    REQUIRE(a.friedman);
    CHECK(a.friedman->test.blocks == 2);
    CHECK(a.friedman->control == 0);
    // Medians p1: A 5.5, B 15.5, C 15.5 -> ranks 1, 2.5, 2.5; p2: A 5.5, B 15.5, C 4 -> 2, 3, 1.
    CHECK(a.friedman->test.meanRanks == std::vector<double>{1.5, 2.75, 1.75});
    CHECK(a.incomplete.empty()); // without a manifest the expected run count is unknown
}

TEST_CASE("analysis: duplicate cells, contradicting specs and unreadable lines are left out and listed",
          "[studies][analysis]")
{
    ScratchDir dir("analysis-bad");
    const std::string line = toJsonLine(record("p", "A", 0, {1.0}));
    writeFileAtomically(dir.file("results.jsonl"), line + "\n" + line + "\n");
    ResultsSet set = loadResultsSet(dir.path().string());
    CHECK(set.records == 1);
    REQUIRE(set.leftOut.size() == 1);
    CHECK_THAT(set.leftOut[0], Catch::Contains("appears twice"));
    RunRecord other = record("p", "A", 1, {2.0});
    other.spec = "A:x=1";
    writeFileAtomically(dir.file("results.jsonl"), line + "\n{broken\n" + toJsonLine(other) + "\n");
    set = loadResultsSet(dir.file("results.jsonl"));
    CHECK(set.records == 1);
    REQUIRE(set.leftOut.size() == 2);
    CHECK_THAT(set.leftOut[0], Catch::Contains("results.jsonl:2: not a JSON record"));
    CHECK_THAT(set.leftOut[1], Catch::Contains("has spec 'A:x=1'"));
    CHECK_THROWS_WITH(loadResultsSet(dir.file("nothing.jsonl")), Catch::Contains("no results file"));
}
