#pragma once
// Report charts drawn by gnuplot (svg terminal): each chart writes its data and script under
// <report>/charts/ and runs gnuplot in the report folder, so every figure can be redrawn by hand with
// `gnuplot charts/<name>.gp`. Colours: one per optimizer in study order, the same in every chart.

#include "junction/framework/study/ResultsAnalysis.h"

#include <string>
#include <vector>

namespace junction
{
    /** "gnuplot 5.4 patchlevel 4"; throws ReportError naming the Debian package when gnuplot is missing. */
    std::string gnuplotVersion();

    class ReportCharts
    {
    public:
        /** folder: the report folder; figures go to <folder>/figures, data and scripts to <folder>/charts. */
        ReportCharts(std::string folder, const ResultsSet &results, const StudyAnalysis &analysis);

        /** Fig. 4: win/tie/loss bars per optimizer over all problems, in rank order. Returns the
            figure's path relative to the report folder. */
        std::string winTieLoss() const;
        /** Fig. 3: one +/=/- matrix panel per problem (row against column). */
        std::string pairwiseMatrices() const;
        /** Fig. 5: median and interquartile band of the best-so-far cost per optimizer on problem p. */
        std::string convergence(std::size_t problem) const;

    private:
        /** Writes charts/<name>.dat (when data is given) and charts/<name>.gp, then runs gnuplot. */
        std::string draw(const std::string &name, const std::string &data, const std::string &script) const;
        std::string header(const std::string &name, int width, int height) const;

        std::string folder_;
        const ResultsSet &results_;
        const StudyAnalysis &analysis_;
    };

    /** A colour per index (tab10 palette, cycling). */
    std::string seriesColour(std::size_t index);
} // namespace junction
