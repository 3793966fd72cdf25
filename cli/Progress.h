#pragma once
// Progress of long work on stderr: a redrawn line on a terminal; otherwise (a log, a pipe) one
// line per 10% done or per minute, whichever comes first.

#include "Context.h"
#include "junction/framework/study/StudyRunner.h"

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace junction::cli
{
    class Progress
    {
    public:
        Progress(std::string label, std::size_t total);
        ~Progress();
        /** Redraws at most ten times a second (on a terminal). */
        void update(std::size_t done, const std::string &detail = {});
        void finish();

    private:
        std::string label_;
        std::size_t total_;
        bool terminal_;
        bool finished_ = false;
        std::size_t lastTenth_ = 0; // off a terminal: the last 10% step printed
        std::chrono::steady_clock::time_point start_;
        std::chrono::steady_clock::time_point lastDraw_;
    };

    /** "12.3 s", or "754 s (12.6 min)" from two minutes on. */
    std::string durationText(double seconds);
    /** "10,30". */
    std::string joinedNumbers(const std::vector<std::size_t> &values);

    /** "load average 1.2 at the start on 2 cores" (/proc/loadavg), or empty where unknown: how loaded
        the machine was when timed work began. */
    std::string loadAverageText();

    /** runStudy with `options` (jobs, folder, runner, isolate, time limit) and a progress line named
        `label` (counting evaluations, showing runs done; none for an empty label); Ctrl-C stops it
        with a word on how to resume. */
    StudySummary runStudyWithProgress(const std::string &label, const StudyDefinition &study, const Context &context,
                                      StudyRunOptions options);
} // namespace junction::cli
