#include "Progress.h"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace junction::cli
{
    std::string durationText(double seconds)
    {
        char text[48];
        if (seconds < 120)
            std::snprintf(text, sizeof text, "%.1f s", seconds);
        else
            std::snprintf(text, sizeof text, "%.0f s (%.1f min)", seconds, seconds / 60);
        return text;
    }

    std::string joinedNumbers(const std::vector<std::size_t> &values)
    {
        std::string out;
        for (std::size_t v : values)
            out += (out.empty() ? "" : ",") + std::to_string(v);
        return out;
    }

    std::string loadAverageText()
    {
        std::ifstream in("/proc/loadavg");
        double load = 0.0;
        if (!(in >> load))
            return {};
        std::ostringstream out;
        out << "load average " << std::fixed << std::setprecision(1) << load << " at the start on "
            << std::thread::hardware_concurrency() << " cores";
        return out.str();
    }

    Progress::Progress(std::string label, std::size_t total)
      : label_(std::move(label))
      , total_(total)
      , terminal_(::isatty(STDERR_FILENO) != 0)
      , start_(std::chrono::steady_clock::now())
      , lastDraw_(start_ - std::chrono::seconds(1))
    {
    }

    Progress::~Progress()
    {
        finish();
    }

    void Progress::update(std::size_t done, const std::string &detail)
    {
        if (finished_)
            return;
        const auto now = std::chrono::steady_clock::now();
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        const double fraction = total_ == 0 ? 1.0 : std::min(1.0, double(done) / double(total_));
        const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
        if (!terminal_)
        {
            const auto tenth = static_cast<std::size_t>(fraction * 10.0);
            if (tenth <= lastTenth_ && now - lastDraw_ < std::chrono::minutes(1))
                return;
            lastTenth_ = std::max(lastTenth_, tenth);
            lastDraw_ = now;
            std::fprintf(stderr, "%s: %3.0f%% (%zu/%zu), %.0fs elapsed, ETA %.0fs  %s\n", label_.c_str(),
                         100.0 * fraction, done, total_, elapsed, eta, detail.c_str());
            std::fflush(stderr);
            return;
        }
        if (done < total_ && now - lastDraw_ < std::chrono::milliseconds(100))
            return;
        lastDraw_ = now;
        constexpr int width = 30;
        const int filled = static_cast<int>(fraction * width);
        std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu  %.0fs elapsed, ETA %.0fs  %s\033[K", label_.c_str(), filled,
                     "##############################", width - filled, "", done, total_, elapsed, eta, detail.c_str());
        std::fflush(stderr);
    }

    void Progress::finish()
    {
        if (terminal_ && !finished_ && lastDraw_ > start_)
            std::fprintf(stderr, "\n");
        finished_ = true;
    }

    namespace
    {
        std::atomic<bool> interrupted{false};

        void onInterrupt(int)
        {
            interrupted = true;
        }
    } // namespace

    StudySummary runStudyWithProgress(const std::string &label, const StudyDefinition &study, const Context &context,
                                      StudyRunOptions options)
    {
        std::unique_ptr<Progress> progress; // made at the first report, when the work left is known
        const std::string &folder = options.output;
        // Ctrl-C: every finished run is already on disk (one line each), so the study stops at the
        // next report with a word on how to resume; a run cut mid-line is redone then.
        const std::string where = folder.empty() ? study.output : folder;
        interrupted = false;
        auto previous = std::signal(SIGINT, onInterrupt);
        options.progress = [&](const StudyProgress &p)
        {
            if (interrupted)
            {
                if (progress)
                    progress->finish();
                std::fprintf(stderr, "\n%zu runs saved in %s; run the same command to resume\n",
                             p.cellsSkipped + p.cellsDone, where.c_str());
                std::fflush(stderr);
                std::_Exit(130);
            }
            if (label.empty())
                return;
            if (!progress)
                progress = std::make_unique<Progress>(label, p.workTotal);
            progress->update(p.workDone, "runs " + std::to_string(p.cellsSkipped + p.cellsDone) + "/" +
                                             std::to_string(p.cellsTotal));
        };
        const StudySummary summary = runStudy(study, context.problems, context.optimizers, options);
        std::signal(SIGINT, previous);
        if (progress)
            progress->finish();
        return summary;
    }
} // namespace junction::cli
