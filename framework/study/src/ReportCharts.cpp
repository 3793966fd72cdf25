#include "junction/framework/study/ReportCharts.h"

#include "junction/framework/AtomicFile.h"
#include "junction/framework/PngExport.h"
#include "junction/framework/Spec.h"
#include "junction/framework/study/Report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <limits>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace junction
{
    namespace
    {
        // The paper's Fig. 4 colours: better in blue, similar in cyan, worse in yellow.
        constexpr const char *kBetter = "#1f4e9c";
        constexpr const char *kEqual = "#3fc1d9";
        constexpr const char *kWorse = "#f5c342";
        constexpr const char *kMissingData = "NaN"; // gnuplot skips undefined points

        constexpr const char *kInstall = "install the Debian package gnuplot-nox (bash scripts/setup.sh)";

        /** A single-quoted gnuplot string: no escapes are processed inside, '' stands for '. */
        std::string quote(const std::string &text)
        {
            std::string out = "'";
            for (char c : text)
                out += c == '\'' ? std::string("''") : std::string(1, c);
            return out + "'";
        }

        std::string number(double v)
        {
            if (!std::isfinite(v))
                return kMissingData;
            std::ostringstream out;
            out.precision(10);
            out << v;
            return out.str();
        }

        /** A chart title for a problem spec: a scenario problem by its scenario's name
            (`lattice:scenario=paper-9` is "paper-9", other parameters follow in parentheses). */
        std::string problemTitle(const std::string &problem)
        {
            Spec spec;
            try
            {
                spec = parseSpec(problem);
            }
            catch (const std::exception &)
            {
                return problem;
            }
            std::string scenario, rest;
            for (const auto &[key, value] : spec.params)
                if (key == "scenario")
                    scenario = value;
                else
                    rest += (rest.empty() ? "" : ", ") + key + "=" + value;
            if (scenario.empty())
                return problem;
            return rest.empty() ? scenario : scenario + " (" + rest + ")";
        }

        /** set xtics ('a' 0, 'b' 1, ...) for categorical axes. */
        std::string tics(const std::string &axis, const std::vector<std::string> &labels,
                         const std::vector<std::size_t> &order)
        {
            std::string out = "set " + axis + "tics (";
            for (std::size_t k = 0; k < order.size(); ++k)
                out += (k ? ", " : "") + quote(labels[order[k]]) + " " + std::to_string(k);
            return out + ") noenhanced\n";
        }

        void runGnuplot(const std::string &folder, const std::string &script, const std::string &log)
        {
            const pid_t pid = ::fork();
            if (pid < 0)
                throw std::runtime_error("cannot start gnuplot: fork failed");
            if (pid == 0)
            {
                if (::chdir(folder.c_str()) != 0)
                    ::_exit(126);
                const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
                if (fd >= 0)
                {
                    ::dup2(fd, STDOUT_FILENO);
                    ::dup2(fd, STDERR_FILENO);
                }
                ::execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char *>(nullptr));
                ::_exit(127);
            }
            int status = 0;
            ::waitpid(pid, &status, 0);
            const std::string logPath = folder + "/" + log;
            const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
            if (code == 127)
                throw ReportError("gnuplot not found: " + std::string(kInstall));
            if (code != 0)
            {
                std::string message;
                try
                {
                    message = readFile(logPath);
                }
                catch (const std::exception &)
                {
                }
                throw std::runtime_error("gnuplot failed on " + folder + "/" + script + ":\n" + message);
            }
            std::filesystem::remove(logPath);
        }
    } // namespace

    std::string seriesColour(std::size_t index)
    {
        static const char *palette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                        "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
        return palette[index % (sizeof(palette) / sizeof(palette[0]))];
    }

    std::string gnuplotVersion()
    {
        FILE *pipe = ::popen("gnuplot --version 2>/dev/null", "r");
        std::string out;
        if (pipe)
        {
            char buffer[256];
            while (std::fgets(buffer, sizeof buffer, pipe))
                out += buffer;
            ::pclose(pipe);
        }
        while (!out.empty() && (out.back() == '\n' || out.back() == ' '))
            out.pop_back();
        if (out.rfind("gnuplot", 0) != 0)
            throw ReportError("gnuplot not found: the report draws its charts with it; " + std::string(kInstall));
        return out;
    }

    ReportCharts::ReportCharts(std::string folder, const ResultsSet &results, const StudyAnalysis &analysis)
      : folder_(std::move(folder))
      , results_(results)
      , analysis_(analysis)
    {
        std::filesystem::create_directories(folder_ + "/figures");
        std::filesystem::create_directories(folder_ + "/charts");
    }

    std::string ReportCharts::header(const std::string &name, int width, int height) const
    {
        std::ostringstream s;
        s << "# Drawn by `junction report`; redraw with: gnuplot charts/" << name << ".gp (in the report folder)\n"
          << "set terminal svg size " << width << "," << height
          << " dynamic enhanced font 'sans,11' background '#ffffff'\n"
          << "set encoding utf8\n"
          << "set output 'figures/" << name << ".svg'\n";
        return s.str();
    }

    std::string ReportCharts::draw(const std::string &name, const std::string &data, const std::string &script) const
    {
        if (!data.empty())
            writeFileAtomically(folder_ + "/charts/" + name + ".dat", data);
        writeFileAtomically(folder_ + "/charts/" + name + ".gp", script);
        runGnuplot(folder_, "charts/" + name + ".gp", "charts/" + name + ".log");
        writePngBeside(folder_ + "/figures/" + name + ".svg");
        return "figures/" + name + ".svg";
    }

    std::string ReportCharts::winTieLoss() const
    {
        std::ostringstream data, s;
        data << "# optimizer-in-rank-order wins ties losses\n";
        for (std::size_t k = 0; k < analysis_.order.size(); ++k)
        {
            const auto &t = analysis_.totals[analysis_.order[k]];
            data << k << " " << t.wins << " " << t.ties << " " << t.losses << "\n";
        }
        const int width = std::max(640, 90 * int(analysis_.order.size()) + 160);
        s << header("win-tie-loss", width, 420) << "set style data histograms\n"
          << "set style histogram clustered gap 1\n"
          << "set style fill solid 1.0 border rgb '#333333'\n"
          << "set boxwidth 0.9\n"
          << "set ylabel 'pairwise comparisons over all problems'\n"
          << "set yrange [0:*]\nset offsets 0, 0, graph 0.08, 0\n" // a bar at the autoscaled top would look cut
          << "set grid ytics\n"
          << "set key outside top center horizontal noenhanced\n"
          << "set xtics rotate by -30 nomirror\n"
          << tics("x", results_.optimizers, analysis_.order) << "plot 'charts/win-tie-loss.dat' using 2 title "
          << quote("better (+)") << " lc rgb '" << kBetter << "', '' using 3 title " << quote("similar (=)")
          << " lc rgb '" << kEqual << "', '' using 4 title " << quote("worse (-)") << " lc rgb '" << kWorse << "'\n";
        return draw("win-tie-loss", data.str(), s.str());
    }

    std::string ReportCharts::pairwiseMatrices() const
    {
        const std::size_t np = results_.problems.size(), no = results_.optimizers.size();
        std::vector<std::size_t> studyOrder(no);
        for (std::size_t i = 0; i < no; ++i)
            studyOrder[i] = i;
        std::ostringstream data, s;
        data << "# per problem (index): column row value symbol; value 1 = row better, 0 = similar, -1 = worse, "
                "2 = diagonal\n";
        for (std::size_t p = 0; p < np; ++p)
        {
            data << "# " << results_.problems[p] << "\n";
            for (std::size_t i = 0; i < no; ++i)
                for (std::size_t j = 0; j < no; ++j)
                {
                    const auto outcome = analysis_.pairwise[p].outcome[i][j];
                    const bool tested = !std::isnan(analysis_.pairwise[p].pValue[i][j]);
                    const int value = i == j ? 2
                                             : (!tested ? 0
                                                        : (outcome == stats::Outcome::Better
                                                               ? 1
                                                               : (outcome == stats::Outcome::Worse ? -1 : 0)));
                    const char *symbol = i == j ? "" : (!tested ? "?" : (value == 1 ? "+" : (value == -1 ? "-" : "=")));
                    data << j << " " << i << " " << value << " \"" << symbol << "\"\n";
                }
            data << "\n\n";
        }
        const std::size_t cols = std::min<std::size_t>(3, np), rows = (np + cols - 1) / cols;
        const int panel = std::max(300, 34 * int(no) + 150);
        s << header("pairwise", int(cols) * panel, int(rows) * panel) << "set palette defined (-1 '" << kWorse
          << "', 0 '" << kEqual << "', 1 '" << kBetter << "', 2 '#dddddd')\n"
          << "set cbrange [-1:2]\nunset colorbox\nset size ratio -1\n"
          << "set xrange [-0.5:" << no - 0.5 << "]\nset yrange [" << no - 0.5 << ":-0.5]\n"
          << "set xtics rotate by 90 right nomirror scale 0 font ',9'\nset ytics nomirror scale 0 font ',9'\n"
          << tics("x", results_.optimizers, studyOrder) << tics("y", results_.optimizers, studyOrder)
          << "set multiplot layout " << rows << "," << cols << "\n";
        for (std::size_t p = 0; p < np; ++p)
            // White symbols on the dark "better" colour, black on the light ones (contrast above 7:1).
            s << "set title " << quote(problemTitle(results_.problems[p])) << " noenhanced\n"
              << "plot 'charts/pairwise.dat' index " << p << " using 1:2:3 with image pixels notitle, '' index " << p
              << " using 1:2:(column(3) == 1 ? strcol(4) : \"\") with labels font ',12' tc rgb '#ffffff' notitle, "
              << "'' index " << p
              << " using 1:2:(column(3) == 1 ? \"\" : strcol(4)) with labels font ',12' tc rgb '#000000' notitle\n";
        s << "unset multiplot\n";
        return draw("pairwise", data.str(), s.str());
    }

    std::string ReportCharts::convergence(std::size_t problem) const
    {
        const std::string name = "convergence-" + std::to_string(problem + 1);
        std::ostringstream data, s;
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        std::vector<std::size_t> plotted;
        for (std::size_t o = 0; o < results_.optimizers.size(); ++o)
        {
            const ConvergenceBand &band = analysis_.convergence[problem][o];
            if (band.evaluations.empty())
                continue;
            data << "# " << results_.optimizers[o] << ": evaluations median q1 q3\n";
            for (std::size_t k = 0; k < band.evaluations.size(); ++k)
            {
                data << band.evaluations[k] << " " << number(band.median[k]) << " " << number(band.q1[k]) << " "
                     << number(band.q3[k]) << "\n";
                for (double v : {band.median[k], band.q1[k], band.q3[k]})
                    if (std::isfinite(v))
                    {
                        lo = std::min(lo, v);
                        hi = std::max(hi, v);
                    }
            }
            data << "\n\n";
            plotted.push_back(o);
        }
        s << header(name, 820, 480) << "set title " << quote(problemTitle(results_.problems[problem]))
          << " noenhanced\n"
          << "set xlabel 'evaluations'\nset ylabel 'best-so-far cost (median, IQR band)'\n"
          << "set grid\nset key outside right top noenhanced\n"
          << "set style fill transparent solid 0.15 noborder\n";
        if (lo > 0.0 && hi / lo > 100.0)
            s << "set logscale y\n";
        s << "plot ";
        for (std::size_t k = 0; k < plotted.size(); ++k)
            s << (k ? ", " : "") << "'charts/" << name << ".dat' index " << k
              << " using 1:3:4 with filledcurves lc rgb '" << seriesColour(plotted[k]) << "' notitle";
        for (std::size_t k = 0; k < plotted.size(); ++k)
            s << ", '' index " << k << " using 1:2 with lines lw 2 lc rgb '" << seriesColour(plotted[k]) << "' title "
              << quote(results_.optimizers[plotted[k]]);
        s << "\n";
        return draw(name, data.str(), s.str());
    }
} // namespace junction
