#pragma once
// What a study report shows, computed from the records: per (problem, optimizer) summaries and
// convergence bands, per-problem pairwise rank-sum verdicts (+/=/-), win/tie/loss totals, and the
// Friedman ranking with Holm post-hoc. Conventions: docs/statistics.md.

#include "junction/framework/study/Results.h"
#include "junction/framework/study/Statistics.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace junction
{
    /** Records grouped by cell, with the study's order of problems and optimizers. */
    struct ResultsSet
    {
        std::string folder;                    // where results.jsonl is
        std::optional<StudyManifest> manifest; // study.json when present
        std::vector<std::string> problems;     // keys in study order (else order of first appearance)
        std::vector<std::string> optimizers;   // labels in study order
        std::vector<std::string> specs;        // full optimizer spec per label
        /** runs[p][o]: the records of problem p and optimizer o, sorted by run index. */
        std::vector<std::vector<std::vector<RunRecord>>> runs;
        std::size_t budget = 0; // the largest budget in the records
        std::size_t records = 0;
        /** Lines left out, each with its place and why: unreadable, a second record of a cell, a
            spec that contradicts the study, a best_x whose size differs from the problem's other runs. */
        std::vector<std::string> leftOut;
    };

    /** Reads <folder>/results.jsonl (and study.json), or a results file given directly. A record that
        does not fit is left out and listed in `leftOut`, never fatal. */
    ResultsSet loadResultsSet(const std::string &folderOrFile);

    struct CellSummary
    {
        std::size_t runs = 0;
        std::vector<double> finals; // final best cost per run, in run order
        double median = 0.0, q1 = 0.0, q3 = 0.0, best = 0.0, worst = 0.0;
        double feasibleRate = 0.0; // fraction of runs whose best point is feasible
        double meanWallTime = 0.0; // seconds
    };

    /** Median and quartiles of the best-so-far cost over the runs after each listed evaluation count. */
    struct ConvergenceBand
    {
        std::vector<std::size_t> evaluations;
        std::vector<double> median, q1, q3;
    };

    struct PairwiseTable
    {
        /** outcome[i][j]: optimizer i (row) against j (column); the diagonal is Equal. */
        std::vector<std::vector<stats::Outcome>> outcome;
        std::vector<std::vector<double>> pValue;
        /** P(a run of i has a lower final cost than a run of j) + ties/2, i.e. 1 - A12(i, j). */
        std::vector<std::vector<double>> pBetter;
    };

    struct WinTieLoss
    {
        std::size_t wins = 0, ties = 0, losses = 0;
    };

    struct FriedmanRanking
    {
        stats::FriedmanResult test;                    // blocks = problems, values = median final cost per optimizer
        std::size_t control = 0;                       // best mean rank
        std::vector<stats::PostHocComparison> postHoc; // each other optimizer against the control
    };

    struct StudyAnalysis
    {
        double alpha = 0.05;
        /** cells[p][o], convergence[p][o], pairwise[p] (over the optimizers with runs on p). */
        std::vector<std::vector<CellSummary>> cells;
        std::vector<std::vector<ConvergenceBand>> convergence;
        std::vector<PairwiseTable> pairwise;
        std::vector<WinTieLoss> totals; // per optimizer, summed over problems and opponents
        /** Optimizers by wins - losses (then wins, then study order): the order of Fig. 4. */
        std::vector<std::size_t> order;
        std::optional<FriedmanRanking> friedman; // needs >= 2 problems and >= 2 optimizers
        /** Cells with fewer runs than the study asks for ("problem / optimizer: 12 of 20 runs"). */
        std::vector<std::string> incomplete;
    };

    /** maxPoints bounds the convergence band's resolution (the last evaluation is always included). */
    StudyAnalysis analyzeResults(const ResultsSet &results, double alpha = 0.05, std::size_t maxPoints = 400);
} // namespace junction
