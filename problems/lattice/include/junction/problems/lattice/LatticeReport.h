#pragma once
// The report's pictures of lattice planning problems (the paper's Figs. 6-8): each instance's map
// with its reference paths, the trajectories of the best runs, and snapshots of one run.

#include "junction/framework/Problem.h"
#include "junction/framework/Registry.h"
#include "junction/framework/study/ResultsAnalysis.h"

#include <string>

namespace junction::problems
{
    /** A study report's section of problem p (a ReportProblemSection): figures when the problem is a
        `lattice` problem of `problems`, else "". */
    std::string latticeFigures(const std::string &reportFolder, const ResultsSet &results, std::size_t problem,
                               const Registry<Problem> &problems);
} // namespace junction::problems
