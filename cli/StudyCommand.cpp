#include "Commands.h"
#include "Progress.h"
#include "junction/framework/study/LauncherRanks.h"
#include "junction/framework/study/StudyRunner.h"
#ifdef JUNCTION_HAVE_MPI
#include "junction/framework/study/mpi/MpiCells.h"
#endif
#include "junction/planners/scenario/Scenario.h"

#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

namespace junction::cli
{
    namespace
    {
        struct StudyOptions
        {
            std::string file;
            std::size_t jobs = 1;
            std::string output;
            bool repair = false;
            bool isolate = false;
            double timeLimit = 0.0; // seconds per run; 0 is none
        };

        /** `suite: paper` is every built-in scenario named paper-<n>, in suite order, as a lattice problem. */
        std::vector<std::string> builtinSuite(const std::string &suite)
        {
            std::vector<std::string> specs;
            std::set<std::string> suites;
            for (const auto &name : planners::builtinScenarioNames())
            {
                const auto dash = name.rfind('-');
                if (dash != std::string::npos)
                    suites.insert(name.substr(0, dash));
                if (name.rfind(suite + "-", 0) == 0)
                    specs.push_back("lattice:scenario=" + name);
            }
            if (specs.empty())
            {
                std::string known;
                for (const auto &s : suites)
                    known += (known.empty() ? "" : ", ") + s;
                throw StudyError("unknown suite '" + suite + "'; built-in suites: " + (known.empty() ? "none" : known));
            }
            return specs;
        }

        void run(const StudyOptions &o, Context &context)
        {
            // Under mpirun/srun every rank runs this; rank 0 alone prints and writes (MpiCells.h).
            const std::size_t ranks = launcherRanks();
#ifdef JUNCTION_HAVE_MPI
            std::unique_ptr<mpi::Session> session;
            if (ranks > 1)
                session = std::make_unique<mpi::Session>();
            const bool lead = !session || session->rank() == 0;
            const CellRunnerFunction runner = session ? session->runner() : CellRunnerFunction{};
#else
            if (ranks > 1)
                throw UsageError("study: started on " + std::to_string(ranks) +
                                 " MPI ranks, but this junction was built without MPI (install libopenmpi-dev, "
                                 "reconfigure and rebuild); run it without mpirun, with --jobs");
            const bool lead = true;
            const CellRunnerFunction runner;
#endif
            const StudyDefinition study = loadStudy(o.file, builtinSuite);
            const std::string folder = o.output.empty() ? study.output : o.output;
            StudyRunOptions options;
            options.jobs = o.jobs;
            options.output = folder;
            options.runner = runner;
            options.isolate = o.isolate;
            options.timeLimit = o.timeLimit;
            if (o.repair && !lead)
                return; // rank 0 alone touches the records
            if (o.repair)
            {
                // Runs nothing: moves the lines that do not fit the study aside (CellRunner.h).
                StudyRunOptions repair;
                repair.output = folder;
                repair.runner = [](const std::string &dir, const CellJob &job, const CellRunOptions &)
                { return rejectUnfitRecords(dir, job); };
                const StudySummary summary = runStudyWithProgress("", study, context, repair);
                for (const std::string &reason : summary.rejectedReasons)
                    std::cout << "rejected " << reason << "\n";
                std::cout << summary.rejected << " line" << (summary.rejected == 1 ? "" : "s") << " moved to "
                          << rejectedFilePath(folder) << ", " << summary.skipped << " records kept"
                          << (summary.repaired ? " (a cut last line was dropped)" : "") << "\n";
                return;
            }
            if (!lead)
            {
                StudyRunOptions worker = options;
                worker.isolate = false; // as before: the ranks other than 0 run cells as they are sent
                runStudyWithProgress("", study, context, worker);
                return;
            }
            std::cout << "study " << study.name << ": " << study.problems.size() << " problems x "
                      << study.optimizers.size() << " optimizers x " << study.runs << " runs, budget " << study.budget
                      << ", seed " << study.seed << ", " << o.jobs << " job" << (o.jobs == 1 ? "" : "s");
            if (ranks > 1)
                std::cout << " on each of " << ranks << " MPI ranks";
            std::cout << std::endl;

            const StudySummary summary = runStudyWithProgress("study", study, context, options);
            std::cout << std::fixed << std::setprecision(1) << summary.completed << " runs done in " << summary.seconds
                      << " s";
            if (summary.skipped > 0)
                std::cout << ", " << summary.skipped << " were already in the results";
            if (summary.repaired)
                std::cout << " (a run cut by an earlier stop was dropped and redone)";
            std::cout << "\nresults: " << summary.resultsPath << "\nreport:  junction report " << folder << "\n";
        }
    } // namespace

    Command addStudyCommand(CLI::App &app, Context &context)
    {
        auto *cmd = app.add_subcommand(
            "study", "Run a study file: every problem x optimizer x run, resumable (see docs/studies.md)");
        auto o = std::make_shared<StudyOptions>();
        cmd->add_option("file", o->file, "study file (YAML)")->required()->check(CLI::ExistingFile);
        cmd->add_option("-j,--jobs", o->jobs, "runs in parallel (threads)")
            ->capture_default_str()
            ->check(positiveInteger());
        cmd->add_option("-o,--output", o->output, "results folder (default: the study's `output`)")
            ->check(outputFolder());
        cmd->add_flag("--repair", o->repair,
                      "run nothing: move the lines of results.jsonl that do not fit the study (unreadable, of no "
                      "cell, made otherwise, duplicated) to results.rejected.jsonl, and say how many");
        cmd->add_flag("--isolate", o->isolate,
                      "run each run in a child process: a run that dies by a signal (a crashing plugin) is recorded "
                      "in failures.jsonl and the study goes on");
        cmd->add_option("--time-limit", o->timeLimit,
                        "end each run after SECONDS of wall time with its best so far, recorded with \"stopped\": "
                        "\"time_limit\" (checked before each evaluation; one started is finished)")
            ->check(positiveNumber());
        return [cmd, o, &context]
        {
            if (*cmd)
                run(*o, context);
        };
    }
} // namespace junction::cli
