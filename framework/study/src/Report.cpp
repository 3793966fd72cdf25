#include "junction/framework/study/Report.h"

#include "junction/framework/AtomicFile.h"
#include "junction/framework/study/ReportCharts.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>

namespace junction
{
    namespace
    {
        std::string fmt(double v, int digits = 6)
        {
            if (std::isnan(v))
                return "n/a";
            if (std::isinf(v))
                return v > 0 ? "inf" : "-inf";
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
            return buffer;
        }

        std::string pValue(double p)
        {
            if (std::isnan(p))
                return "n/a";
            return p < 1e-4 ? "<1e-4" : fmt(p, 3);
        }

        /** Text inside a Markdown table cell: the pipe would end the cell. */
        std::string cell(const std::string &text)
        {
            std::string out;
            for (char c : text)
                out += c == '|' ? std::string("\\|") : std::string(1, c);
            return out;
        }

        std::string code(const std::string &text)
        {
            std::string out = "`"; // appending, not "`" + ..., avoids a GCC 12 -Wrestrict false positive
            out += cell(text);
            out += '`';
            return out;
        }

        const char *symbol(stats::Outcome o)
        {
            switch (o)
            {
            case stats::Outcome::Better:
                return "+";
            case stats::Outcome::Worse:
                return "−";
            case stats::Outcome::Equal:
                break;
            }
            return "=";
        }

        void protocol(std::ostream &md, const ResultsSet &r, double alpha)
        {
            md << "## Protocol\n\n";
            if (r.manifest)
            {
                const auto &m = *r.manifest;
                md << "| | |\n|---|---|\n"
                   << "| study file | " << code(m.source) << " |\n"
                   << "| problems | " << m.problems.size() << " |\n"
                   << "| optimizers | " << m.optimizers.size() << " |\n"
                   << "| independent runs per problem and optimizer | " << m.runs << " |\n"
                   << "| evaluation budget per run (MaxFEs) | " << m.budget << " |\n"
                   << "| master seed | " << m.seed << " |\n"
                   << "| records | " << r.records << " of " << m.runs * m.problems.size() * m.optimizers.size()
                   << " |\n\n";
            }
            else
                md << "No study.json beside the results: the protocol below is what the " << r.records
                   << " records contain.\n\n";
            md << "| optimizer | every parameter value |\n|---|---|\n";
            for (std::size_t o = 0; o < r.optimizers.size(); ++o)
                md << "| " << cell(r.optimizers[o]) << " | " << code(r.specs[o]) << " |\n";
            md << "\nProblems, in study order: ";
            for (std::size_t p = 0; p < r.problems.size(); ++p)
                md << (p ? ", " : "") << (p + 1) << ". " << code(r.problems[p]);
            md << ".\n\n"
               << "**Statistics.** Per problem, the final best costs of two optimizers' runs are compared with "
                  "the two-sided Wilcoxon rank-sum (Mann-Whitney U) test at "
               << fmt(alpha, 3)
               << " significance: exact p-values when the pooled sample has no ties and n1·n2 ≤ 2500, else the "
                  "normal approximation with tie and continuity corrections. Lower cost is better; a run whose "
                  "best point is infeasible carries the problem's penalty cost and is ranked by it. "
                  "**Sign convention:** the row optimizer against the column optimizer; `+` the row is "
                  "significantly better (lower mean rank of its costs), `−` significantly worse, `=` no "
                  "significant difference. Formulas and worked values: docs/statistics.md.\n\n";
        }

        void overall(std::ostream &md, const ResultsSet &r, const StudyAnalysis &a, ReportCharts &charts)
        {
            md << "## Overall: wins, ties and losses (Fig. 4)\n\n"
               << "![Win/tie/loss counts per optimizer](" << charts.winTieLoss() << ")\n\n"
               << "Counts of pairwise comparisons over all problems and opponents in which the optimizer is "
                  "significantly better (+, blue), similar (=, cyan) or significantly worse (−, yellow). "
                  "Optimizers are ordered by wins minus losses (then wins).\n\n"
               << "| rank | optimizer | + | = | − | net |" << (a.friedman ? " Friedman mean rank |" : "")
               << "\n|---|---|---|---|---|---|" << (a.friedman ? "---|" : "") << "\n";
            for (std::size_t k = 0; k < a.order.size(); ++k)
            {
                const std::size_t o = a.order[k];
                const auto &t = a.totals[o];
                md << "| " << k + 1 << " | " << cell(r.optimizers[o]) << " | " << t.wins << " | " << t.ties << " | "
                   << t.losses << " | " << long(t.wins) - long(t.losses) << " |";
                if (a.friedman)
                    md << " " << fmt(a.friedman->test.meanRanks[o], 4) << " |";
                md << "\n";
            }
            md << "\n";
            if (!a.friedman)
            {
                md << "Friedman test: not computed (it needs at least two problems on which every optimizer has "
                      "runs).\n\n";
                return;
            }
            const auto &f = *a.friedman;
            md << "**Friedman test** over " << f.test.blocks << " problems (blocks) and " << f.test.treatments
               << " optimizers, on the median final cost of each (problem, optimizer): χ²_F = "
               << fmt(f.test.chiSquare, 4) << " with " << f.test.treatments - 1
               << " degrees of freedom, p = " << pValue(f.test.pValue)
               << "; Iman-Davenport F = " << fmt(f.test.imanDavenportF, 4) << ", p = " << pValue(f.test.imanDavenportP)
               << ". Post-hoc: each optimizer against the best-ranked one (" << cell(r.optimizers[f.control])
               << "), z = (R_j − R_control)/sqrt(k(k+1)/(6N)), two-sided, Holm adjusted.\n\n"
               << "| optimizer | mean rank | z | p | Holm p | differs at " << fmt(a.alpha, 3) << " |\n"
               << "|---|---|---|---|---|---|\n"
               << "| " << cell(r.optimizers[f.control]) << " (control) | " << fmt(f.test.meanRanks[f.control], 4)
               << " | | | | |\n";
            for (const auto &c : f.postHoc)
                md << "| " << cell(r.optimizers[c.treatment]) << " | " << fmt(f.test.meanRanks[c.treatment], 4) << " | "
                   << fmt(c.z, 3) << " | " << pValue(c.pValue) << " | " << pValue(c.holmP) << " | "
                   << (c.holmP <= a.alpha ? "yes" : "no") << " |\n";
            md << "\n";
        }

        /** `recorded`: the records as written (their costs), for the problem sections that replay runs. */
        void perProblem(std::ostream &md, const ResultsSet &r, const ResultsSet &recorded, const StudyAnalysis &a,
                        ReportCharts &charts, const std::string &folder, const ReportProblemSection &section)
        {
            md << "## Pairwise comparisons per problem (Fig. 3)\n\n"
               << "![Pairwise +/=/- matrices](" << charts.pairwiseMatrices() << ")\n\n"
               << "Row optimizer against column optimizer: `+` (blue) row significantly better, `=` (cyan) no "
                  "significant difference, `−` (yellow) row significantly worse.\n\n"
               << "## Results per problem\n\n";
            const std::size_t control = 0; // the study's first optimizer, by convention the proposed method
            for (std::size_t p = 0; p < r.problems.size(); ++p)
            {
                md << "### " << p + 1 << ". " << code(r.problems[p]) << "\n\n"
                   << "| optimizer | runs | median | IQR (Q1 – Q3) | best | worst | feasible | p vs "
                   << cell(r.optimizers[control]) << " | P(" << cell(r.optimizers[control])
                   << " better) | mean wall s |\n|---|---|---|---|---|---|---|---|---|---|\n";
                for (std::size_t o = 0; o < r.optimizers.size(); ++o)
                {
                    const CellSummary &c = a.cells[p][o];
                    md << "| " << cell(r.optimizers[o]) << " | " << c.runs << " | ";
                    if (c.runs == 0)
                    {
                        md << "| | | | | | | |\n";
                        continue;
                    }
                    md << fmt(c.median) << " | " << fmt(c.q1) << " – " << fmt(c.q3) << " | " << fmt(c.best) << " | "
                       << fmt(c.worst) << " | " << fmt(100.0 * c.feasibleRate, 3) << "% | ";
                    if (o == control)
                        md << " | | "; // no p-value and no probability against itself
                    else
                        md << pValue(a.pairwise[p].pValue[control][o]) << " | "
                           << fmt(a.pairwise[p].pBetter[control][o], 3) << " | ";
                    md << fmt(c.meanWallTime, 3) << " |\n";
                }
                md << "\n| row vs column |";
                for (const auto &label : r.optimizers)
                    md << " " << cell(label) << " |";
                md << "\n|---|";
                for (std::size_t o = 0; o < r.optimizers.size(); ++o)
                    md << "---|";
                md << "\n";
                for (std::size_t i = 0; i < r.optimizers.size(); ++i)
                {
                    md << "| " << cell(r.optimizers[i]) << " |";
                    for (std::size_t j = 0; j < r.optimizers.size(); ++j)
                        md << " " << (i == j ? "·" : symbol(a.pairwise[p].outcome[i][j])) << " |";
                    md << "\n";
                }
                md << "\n![Convergence on problem " << p + 1 << "](" << charts.convergence(p) << ")\n\n"
                   << "Median (line) and interquartile range (band) over the runs of the best cost found after "
                      "each number of evaluations (Fig. 5).\n\n";
                if (section)
                    md << section(folder, recorded, p);
            }
        }
    } // namespace

    std::string writeReport(const ReportOptions &options)
    {
        const ResultsSet recorded = loadResultsSet(options.results);
        ResultsSet results = recorded;
        if (results.records == 0)
            throw ReportError("'" + options.results + "' holds no finished runs yet");
        if (!options.measure.empty())
        {
            // Every final value becomes the measure of the run's best evaluation; the best-so-far
            // traces (Fig. 5) stay costs.
            bool found = false;
            std::set<std::string> known;
            for (auto &problem : results.runs)
                for (auto &cell : problem)
                    for (RunRecord &r : cell)
                    {
                        for (const auto &[key, value] : r.metrics)
                            known.insert(key);
                        const auto it = r.metrics.find(options.measure);
                        found = found || it != r.metrics.end();
                        r.bestCost =
                            r.feasible && it != r.metrics.end() ? it->second : std::numeric_limits<double>::infinity();
                    }
            if (!found)
            {
                std::string list;
                for (const std::string &k : known)
                    list += (list.empty() ? "" : ", ") + k;
                throw ReportError("--measure " + options.measure +
                                  ": no record has this metric (known: " + (list.empty() ? "none" : list) + ")");
            }
        }
        const std::string folder =
            options.out.empty()
                ? (std::filesystem::path(results.folder.empty() ? "." : results.folder) / "report").string()
                : options.out;
        const std::string gnuplot = gnuplotVersion();
        const StudyAnalysis analysis = analyzeResults(results, options.alpha);
        ReportCharts charts(folder, results, analysis);

        std::ostringstream md;
        md << "# Study report: " << (results.manifest ? results.manifest->name : results.folder) << "\n\n";
        if (results.manifest && !results.manifest->description.empty())
            md << results.manifest->description << "\n\n";
        md << "Made with `" << options.command << "` by Junction " << JUNCTION_VERSION << "; charts drawn by "
           << gnuplot << " (svg terminal; data and scripts in `charts/`). Everything here is computed from the "
           << results.records
           << " run records of `results.jsonl`; only the wall times depend on the machine "
              "that ran the study.\n\n";
        if (!results.leftOut.empty())
        {
            md << "**Records left out:** " << results.leftOut.size()
               << " lines of the results do not fit the study and are not counted "
                  "(`junction study --repair` moves them to results.rejected.jsonl).\n\n";
            for (const auto &line : results.leftOut)
                md << "- " << line << "\n";
            md << "\n";
            for (const auto &line : results.leftOut)
                std::cerr << "report: left out " << line << "\n";
        }
        if (!analysis.incomplete.empty())
        {
            md << "**Incomplete study:** " << analysis.incomplete.size()
               << " cells have fewer runs than the study asks for; their tests use the runs present.\n\n";
            for (const auto &line : analysis.incomplete)
                md << "- " << line << "\n";
            md << "\n";
        }
        if (!options.measure.empty())
            md << "**Ranked by the measure `" << options.measure
               << "`** of each run's best evaluation (smaller is better; a run without a feasible point ranks "
                  "last): the tables, tests and figures below read it where they say cost, except the "
                  "convergence curves, which stay the optimized cost.\n\n";
        protocol(md, results, options.alpha);
        overall(md, results, analysis, charts);
        perProblem(md, results, recorded, analysis, charts, folder, options.problemSection);

        const std::string path = (std::filesystem::path(folder) / "report.md").string();
        writeFileAtomically(path, md.str());
        return path;
    }
} // namespace junction
