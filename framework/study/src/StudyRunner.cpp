#include "junction/framework/study/StudyRunner.h"

#include "junction/framework/AtomicFile.h"
#include "junction/framework/study/Results.h"

#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <vector>

namespace junction
{
    namespace
    {
        std::string describe(const StudyDefinition &study, const StudyCell &cell)
        {
            return "problem '" + study.problems[cell.problem].key + "', optimizer '" +
                   study.optimizers[cell.optimizer].label + "', run " + std::to_string(cell.run);
        }

        /** A cell's key in the runner: the record's (problem, optimizer label, run), readable in messages. */
        std::string cellKey(const std::string &problem, const std::string &optimizer, std::size_t run)
        {
            return "(problem '" + problem + "', optimizer '" + optimizer + "', run " + std::to_string(run) + ")";
        }

        StudyManifest manifestOf(const StudyDefinition &study, const std::vector<std::string> &canonical)
        {
            StudyManifest m;
            m.name = study.name;
            m.description = study.description;
            m.source = study.source;
            for (const auto &p : study.problems)
                m.problems.push_back(p.key);
            for (std::size_t i = 0; i < study.optimizers.size(); ++i)
                m.optimizers.push_back({study.optimizers[i].label, toString(study.optimizers[i].spec), canonical[i]});
            m.runs = study.runs;
            m.budget = study.budget;
            m.seed = study.seed;
            if (study.seeding == StudySeeding::RunIndex)
                m.seeding = "run-index";
            m.instanceParameter = study.instanceParameter;
            for (const auto &p : study.problems)
                if (p.budget != 0 && p.budget != study.budget)
                {
                    for (const auto &q : study.problems)
                        m.budgets.push_back(q.budget != 0 ? q.budget : study.budget);
                    break;
                }
            return m;
        }

        RunRecord recordOf(const StudyDefinition &study, const StudyCell &cell, const std::string &canonical,
                           const ObservedProblem &observed, double cpuSeconds)
        {
            RunRecord r;
            r.problem = study.problems[cell.problem].key;
            r.optimizer = study.optimizers[cell.optimizer].label;
            r.spec = canonical;
            r.run = cell.run;
            r.seed = cell.seed;
            r.problemSeed = cell.problemSeed;
            r.budget = cell.budget;
            r.evaluations = observed.evaluations();
            r.bestCost = observed.hasBest() ? observed.bestCost() : std::numeric_limits<double>::infinity();
            r.feasible = observed.hasBest() && observed.best().feasible;
            r.bestX = observed.bestX();
            r.wallTime = observed.elapsedSeconds();
            r.cpuTime = cpuSeconds;
            r.metrics = observed.hasBest() ? observed.best().metrics : std::map<std::string, double>{};
            r.improvements = RunRecord::compress(observed.trace());
            if (observed.stoppedByTimeLimit())
                r.stopped = "time_limit";
            return r;
        }
    } // namespace

    std::string studyManifestPath(const std::string &folder)
    {
        return (std::filesystem::path(folder) / "study.json").string();
    }

    StudySummary runStudy(const StudyDefinition &study, const Registry<Problem> &problems,
                          const Registry<Optimizer> &optimizers, const StudyRunOptions &options)
    {
        validateStudy(study, problems, optimizers);
        const std::string folder = options.output.empty() ? study.output : options.output;

        std::vector<std::string> canonical;
        std::vector<OptimizerPtr> optimizerObjects; // minimize() is const and thread-safe: one per entry
        for (const auto &o : study.optimizers)
        {
            canonical.push_back(canonicalSpec(optimizers, o.spec));
            optimizerObjects.push_back(optimizers.create(o.spec));
        }
        const std::vector<StudyCell> cells = studyCells(study);

        // Problem::setRunSeed changes an instance, so every worker has its own instances (this also
        // meets ThreadSafety::None and Basic); created on first use and reused across runs, unless
        // each run has its own instance parameter.
        const std::size_t workers = std::max<std::size_t>(1, options.jobs);
        std::vector<std::map<std::size_t, ProblemPtr>> instances(workers);

        CellJob job;
        job.cells = cells.size();
        job.source = study.source;
        job.key = [&](std::size_t i)
        {
            const StudyCell &c = cells[i];
            return cellKey(study.problems[c.problem].key, study.optimizers[c.optimizer].label, c.run);
        };
        job.describe = [&](std::size_t i) { return describe(study, cells[i]); };
        job.recordKey = [](const std::string &line, const std::string &where)
        {
            const RunRecord r = recordFromJson(line, where);
            return cellKey(r.problem, r.optimizer, r.run);
        };
        job.checkRecord = [&](std::size_t i, const std::string &line, const std::string &where)
        {
            const RunRecord r = recordFromJson(line, where);
            const StudyCell &cell = cells[i];
            const std::string what = "record " + cellKey(r.problem, r.optimizer, r.run);
            const std::string advice = "; run it with another 'output' folder, or remove the folder to start over";
            if (r.spec != canonical[cell.optimizer])
                throw StudyError(where + ": " + what + " was made with '" + r.spec + "', the study now gives '" +
                                 canonical[cell.optimizer] + "'" + advice);
            if (r.seed != cell.seed || r.problemSeed != cell.problemSeed || r.budget != cell.budget)
                throw StudyError(where + ": " + what + " was made with another seed or budget" + advice);
        };
        job.work = [&](std::size_t i) { return cells[i].budget; };
        job.ready = [&] { writeFileAtomically(studyManifestPath(folder), toJson(manifestOf(study, canonical))); };
        job.run = [&](std::size_t i, CellWorker &worker)
        {
            const StudyCell &cell = cells[i];
            ProblemPtr fresh;
            ProblemPtr *problem = &fresh;
            if (study.instanceParameter.empty())
                problem = &instances[worker.index()][cell.problem];
            if (!*problem)
                *problem = problems.create(cellProblemSpec(study, cell));
            (*problem)->setRunSeed(cell.problemSeed);
            ObservedProblem observed(**problem, cell.budget);
            observed.setTimeLimit(options.timeLimit);
            observed.setListener([&](const ObservedProblem &) { worker.addWork(1); });
            Rng rng(cell.seed);
            const double start = threadCpuSeconds();
            optimizerObjects[cell.optimizer]->minimize(observed, rng);
            const double cpu = threadCpuSeconds() - start;
            return toJsonLine(recordOf(study, cell, canonical[cell.optimizer], observed, cpu));
        };

        CellRunOptions run;
        run.jobs = workers;
        run.isolate = options.isolate;
        run.progress = options.progress;
        CellRunSummary done;
        try
        {
            done = options.runner ? options.runner(folder, job, run) : runCells(folder, job, run);
        }
        catch (const RunnerError &e)
        {
            throw StudyError(e.what());
        }
        return done;
    }
} // namespace junction
