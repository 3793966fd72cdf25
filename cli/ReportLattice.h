#pragma once
// The report's pictures of lattice planning problems (the paper's Figs. 6-8): each instance's map
// with its reference paths, the trajectories of the best runs, and snapshots of one run.

#include "Context.h"
#include "junction/framework/study/ResultsAnalysis.h"

#include <string>

namespace junction::cli
{
    /** Markdown for problem p's section: figures when the problem is a `lattice` problem, else "". */
    std::string latticeFigures(const std::string &reportFolder, const ResultsSet &results, std::size_t problem,
                               const Context &context);
} // namespace junction::cli
