#include "junction/framework/study/ResultsAnalysis.h"

#include "junction/framework/study/JsonLines.h"
#include "junction/framework/study/StudyRunner.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <numeric>
#include <set>

namespace junction
{
    namespace
    {
        std::size_t indexOf(std::vector<std::string> &names, const std::string &name)
        {
            const auto it = std::find(names.begin(), names.end(), name);
            if (it != names.end())
                return std::size_t(it - names.begin());
            names.push_back(name);
            return names.size() - 1;
        }

        CellSummary summarize(const std::vector<RunRecord> &runs)
        {
            CellSummary c;
            c.runs = runs.size();
            if (runs.empty())
                return c;
            double feasible = 0.0, wall = 0.0;
            for (const auto &r : runs)
            {
                c.finals.push_back(r.bestCost);
                feasible += r.feasible ? 1.0 : 0.0;
                wall += r.wallTime;
            }
            c.median = stats::median(c.finals);
            c.q1 = stats::quantile(c.finals, 0.25);
            c.q3 = stats::quantile(c.finals, 0.75);
            c.best = *std::min_element(c.finals.begin(), c.finals.end());
            c.worst = *std::max_element(c.finals.begin(), c.finals.end());
            c.feasibleRate = feasible / double(runs.size());
            c.meanWallTime = wall / double(runs.size());
            return c;
        }

        std::vector<std::size_t> evaluationGrid(std::size_t budget, std::size_t maxPoints)
        {
            std::vector<std::size_t> grid;
            if (budget == 0)
                return grid;
            if (budget <= maxPoints || maxPoints < 2)
            {
                grid.resize(budget);
                std::iota(grid.begin(), grid.end(), std::size_t{1});
                return grid;
            }
            for (std::size_t i = 0; i < maxPoints; ++i)
            {
                const auto k = std::size_t(std::llround(1.0 + double(i) * double(budget - 1) / double(maxPoints - 1)));
                if (grid.empty() || k > grid.back())
                    grid.push_back(k);
            }
            return grid;
        }

        ConvergenceBand band(const std::vector<RunRecord> &runs, const std::vector<std::size_t> &grid)
        {
            ConvergenceBand b;
            if (runs.empty())
                return b;
            b.evaluations = grid;
            std::vector<double> values(runs.size());
            for (std::size_t k : grid)
            {
                for (std::size_t r = 0; r < runs.size(); ++r)
                    values[r] = runs[r].bestAt(k);
                b.median.push_back(stats::median(values));
                b.q1.push_back(stats::quantile(values, 0.25));
                b.q3.push_back(stats::quantile(values, 0.75));
            }
            return b;
        }

        PairwiseTable pairwise(const std::vector<CellSummary> &cells, double alpha)
        {
            const std::size_t n = cells.size();
            PairwiseTable t;
            t.outcome.assign(n, std::vector<stats::Outcome>(n, stats::Outcome::Equal));
            t.pValue.assign(n, std::vector<double>(n, std::nan("")));
            t.pBetter.assign(n, std::vector<double>(n, std::nan("")));
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t j = 0; j < n; ++j)
                {
                    if (i == j || cells[i].finals.empty() || cells[j].finals.empty())
                        continue;
                    const auto test = stats::rankSumTest(cells[i].finals, cells[j].finals);
                    t.pValue[i][j] = test.pValue;
                    t.pBetter[i][j] = 1.0 - stats::varghaDelaneyA12(cells[i].finals, cells[j].finals);
                    t.outcome[i][j] = stats::compareMinimizing(cells[i].finals, cells[j].finals, alpha);
                }
            return t;
        }
    } // namespace

    ResultsSet loadResultsSet(const std::string &folderOrFile)
    {
        ResultsSet set;
        std::string resultsPath;
        if (std::filesystem::is_directory(folderOrFile))
        {
            set.folder = folderOrFile;
            resultsPath = resultsFilePath(folderOrFile);
        }
        else
        {
            resultsPath = folderOrFile;
            set.folder = std::filesystem::path(folderOrFile).parent_path().string();
        }
        if (!std::filesystem::exists(resultsPath))
            throw ResultsError("no results file '" + resultsPath + "'");
        const std::string manifestPath = studyManifestPath(set.folder.empty() ? "." : set.folder);
        if (std::filesystem::exists(manifestPath))
        {
            set.manifest = readManifest(manifestPath);
            set.problems = set.manifest->problems;
            for (const auto &o : set.manifest->optimizers)
            {
                set.optimizers.push_back(o.label);
                set.specs.push_back(o.canonical);
            }
        }

        // A record that does not fit is left out with the reason (ResultsSet::leftOut), never fatal:
        // one damaged line must not hide the rest of a study.
        std::vector<RunRecord> records;
        for (const JsonLine &line : readJsonLines(resultsPath).lines)
            try
            {
                records.push_back(recordFromJson(line.text, resultsPath + ":" + std::to_string(line.number)));
            }
            catch (const ResultsError &e)
            {
                set.leftOut.push_back(e.what());
            }
        std::map<std::string, std::map<std::size_t, std::size_t>> dimensions; // problem -> best_x size -> count
        for (const RunRecord &r : records)
            if (!r.bestX.empty())
                ++dimensions[r.problem][r.bestX.size()];
        std::set<std::tuple<std::string, std::string, std::size_t>> seen;
        for (RunRecord &r : records)
        {
            const std::string what = resultsPath + ": record (problem '" + r.problem + "', optimizer '" + r.optimizer +
                                     "', run " + std::to_string(r.run) + ")";
            const std::size_t p = indexOf(set.problems, r.problem);
            const std::size_t o = indexOf(set.optimizers, r.optimizer);
            std::size_t dimension = 0, most = 0;
            for (const auto &[size, count] : dimensions[r.problem])
                if (count > most)
                    dimension = size, most = count;
            std::string wrong;
            if (o < set.specs.size() && set.specs[o] != r.spec)
                wrong = " has spec '" + r.spec + "' where the study has '" + set.specs[o] + "'";
            else if (!r.bestX.empty() && r.bestX.size() != dimension)
                wrong = " has a best_x of " + std::to_string(r.bestX.size()) +
                        " values where the problem's other runs have " + std::to_string(dimension);
            else if (!seen.insert({r.problem, r.optimizer, r.run}).second)
                wrong = " appears twice";
            if (!wrong.empty())
            {
                set.leftOut.push_back(what + wrong);
                continue;
            }
            if (o == set.specs.size())
                set.specs.push_back(r.spec);
            set.runs.resize(set.problems.size());
            for (auto &row : set.runs)
                row.resize(set.optimizers.size());
            set.budget = std::max(set.budget, r.budget);
            set.runs[p][o].push_back(std::move(r));
            ++set.records;
        }
        set.runs.resize(set.problems.size());
        for (auto &row : set.runs)
        {
            row.resize(set.optimizers.size());
            for (auto &cell : row)
                std::sort(cell.begin(), cell.end(),
                          [](const RunRecord &a, const RunRecord &b) { return a.run < b.run; });
        }
        if (set.manifest)
            set.budget = std::max(set.budget, set.manifest->budget);
        return set;
    }

    StudyAnalysis analyzeResults(const ResultsSet &results, double alpha, std::size_t maxPoints)
    {
        StudyAnalysis a;
        a.alpha = alpha;
        const std::size_t np = results.problems.size(), no = results.optimizers.size();
        const std::size_t expectedRuns = results.manifest ? results.manifest->runs : 0;
        const auto grid = evaluationGrid(results.budget, maxPoints);
        a.totals.assign(no, {});
        for (std::size_t p = 0; p < np; ++p)
        {
            std::vector<CellSummary> row;
            std::vector<ConvergenceBand> bands;
            for (std::size_t o = 0; o < no; ++o)
            {
                const auto &runs = results.runs[p][o];
                row.push_back(summarize(runs));
                bands.push_back(band(runs, grid));
                if (runs.size() < expectedRuns)
                    a.incomplete.push_back(results.problems[p] + " / " + results.optimizers[o] + ": " +
                                           std::to_string(runs.size()) + " of " + std::to_string(expectedRuns) +
                                           " runs");
            }
            PairwiseTable table = pairwise(row, alpha);
            for (std::size_t i = 0; i < no; ++i)
                for (std::size_t j = 0; j < no; ++j)
                {
                    if (i == j || row[i].finals.empty() || row[j].finals.empty())
                        continue;
                    switch (table.outcome[i][j])
                    {
                    case stats::Outcome::Better:
                        ++a.totals[i].wins;
                        break;
                    case stats::Outcome::Equal:
                        ++a.totals[i].ties;
                        break;
                    case stats::Outcome::Worse:
                        ++a.totals[i].losses;
                        break;
                    }
                }
            a.cells.push_back(std::move(row));
            a.convergence.push_back(std::move(bands));
            a.pairwise.push_back(std::move(table));
        }

        a.order.resize(no);
        std::iota(a.order.begin(), a.order.end(), std::size_t{0});
        std::stable_sort(a.order.begin(), a.order.end(),
                         [&](std::size_t x, std::size_t y)
                         {
                             const auto net = [&](std::size_t i)
                             { return long(a.totals[i].wins) - long(a.totals[i].losses); };
                             if (net(x) != net(y))
                                 return net(x) > net(y);
                             return a.totals[x].wins > a.totals[y].wins;
                         });

        // Friedman over the problems on which every optimizer has runs.
        std::vector<std::vector<double>> table;
        for (std::size_t p = 0; p < np; ++p)
        {
            std::vector<double> medians;
            for (std::size_t o = 0; o < no; ++o)
                if (a.cells[p][o].runs > 0)
                    medians.push_back(a.cells[p][o].median);
            if (medians.size() == no)
                table.push_back(std::move(medians));
        }
        if (table.size() >= 2 && no >= 2)
        {
            FriedmanRanking f;
            f.test = stats::friedmanTest(table);
            f.control = std::size_t(std::min_element(f.test.meanRanks.begin(), f.test.meanRanks.end()) -
                                    f.test.meanRanks.begin());
            f.postHoc = stats::friedmanPostHoc(f.test, f.control);
            a.friedman = std::move(f);
        }
        return a;
    }
} // namespace junction
