#include "junction/planners/Comparison.h"

#include "junction/framework/AtomicFile.h"
#include "junction/framework/PeakMemory.h"
#include "junction/framework/Rng.h"
#include "junction/framework/study/CellRunner.h"
#include "junction/framework/study/JsonLines.h"
#include "junction/planners/ComparisonLog.h"
#include "junction/planners/ComparisonManifest.h"
#include "junction/planners/ComparisonReport.h"
#include "junction/planners/PlannerFailure.h"
#include "junction/planners/scenario/PlanningError.h"
#include "junction/planners/scenario/Solution.h"

#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <set>
#include <sstream>
#include <string_view>

namespace junction::planners
{
    namespace ob = ompl::base;
    namespace ot = ompl::tools;

    namespace
    {
        double number(const ot::Benchmark::RunProperties &run, const std::string &key, double fallback)
        {
            const auto it = run.find(key);
            if (it == run.end() || it->second.empty())
                return fallback;
            return std::strtod(it->second.c_str(), nullptr);
        }

        bool flag(const ot::Benchmark::RunProperties &run, const std::string &key)
        {
            const auto it = run.find(key);
            return it != run.end() && (it->second == "1" || it->second == "true");
        }

        /** The first progress sample with a finite best cost, if the planner reports one (BIT*, ABIT*
            and AIT* call it "best cost DOUBLE"). */
        double firstFiniteCost(const ot::Benchmark::RunProgressData &progress)
        {
            for (const auto &sample : progress)
            {
                auto cost = sample.find("best cost REAL");
                if (cost == sample.end())
                    cost = sample.find("best cost DOUBLE");
                const auto time = sample.find("time REAL");
                if (cost != sample.end() && time != sample.end() &&
                    std::isfinite(std::strtod(cost->second.c_str(), nullptr)))
                    return std::strtod(time->second.c_str(), nullptr);
            }
            return std::numeric_limits<double>::quiet_NaN();
        }

        std::string text(double v)
        {
            std::ostringstream out;
            out.precision(10);
            out << v;
            return out.str();
        }

        /** OMPL 1.5.2 hands every new RNG a seed from one global generator; RNG::setSeed reseeds that
            generator even after seeds were handed out, but logs an error then (it is only
            reproducible if nothing else draws seeds meanwhile, which holds for one cell at a time).
            The mutex keeps concurrent cells from restoring each other's log level. */
        void seedOmpl(std::uint32_t seed)
        {
            static std::mutex mutex;
            const std::lock_guard<std::mutex> guard(mutex);
            const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed);
            ompl::msg::setLogLevel(level);
        }

        /** One run of one planner, in its own single-run Benchmark on a fresh problem, so that nothing
            of an earlier cell (samplers, caches, RNGs) reaches it. */
        RunRecord runCell(const Scenario &scenario, const std::string &spec, RunRecord r,
                          const ComparisonSettings &settings, const PlannerRegistry &registry,
                          const Registry<Optimizer> *optimizers, std::vector<RobotTrajectory> &plan)
        {
            seedOmpl(r.omplSeed);
            CentralizedProblem problem(scenario, settings.problem);
            const ob::PlannerPtr planner = allocatePlanner(registry, spec, PlannerContext{&problem, optimizers});
            ot::Benchmark benchmark(problem.setup(), scenario.name);
            benchmark.addPlanner(planner);
            problem.setup().setPlanner(planner); // else SimpleSetup::setup allocates a default one

            benchmark.setPreRunEvent([&](const ob::PlannerPtr &p) { seedPlanner(*p, r.seed); });
            benchmark.setPostRunEvent(
                [&](const ob::PlannerPtr &p, ot::Benchmark::RunProperties &run)
                {
                    bool validated = false;
                    ompl::geometric::SimpleSetup &setup = problem.setup();
                    if (setup.haveExactSolutionPath())
                    {
                        const PathCheck check = checkCompositePath(problem, setup.getSolutionPath());
                        validated = check.validated;
                        r.note = check.reason;
                        if (validated)
                        {
                            plan = check.trajectories;
                            run["sum path length REAL"] = text(check.sumLength);
                            run["makespan REAL"] = text(check.makespan);
                            run["flowtime REAL"] = text(check.flowtime);
                            run["delay REAL"] = text(check.delay);
                            run["min clearance REAL"] = text(check.minClearance);
                            run["waits INTEGER"] = std::to_string(check.waits);
                        }
                    }
                    else if (setup.haveSolutionPath())
                        r.note = "approximate solution only";
                    else if (const auto *failing = dynamic_cast<const PlannerFailure *>(p.get()))
                        r.note = failing->failure(); // PP's unplanned robot, a planner's exception
                    run["validated BOOLEAN"] = std::to_string(validated ? 1 : 0);
                    run["ompl seed INTEGER"] = std::to_string(r.omplSeed);
                });

            const ot::Benchmark::Request request(settings.timeLimit, settings.memoryLimit, 1, progressInterval, false,
                                                 false, settings.simplify);
            benchmark.benchmark(request);
            const ot::Benchmark::CompleteExperiment &experiment = benchmark.getRecordedExperimentData();
            if (experiment.planners.size() != 1 || experiment.planners.front().runs.size() != 1)
                throw ComparisonError("the benchmark recorded no run");
            const ot::Benchmark::PlannerExperiment &pe = experiment.planners.front();
            const ot::Benchmark::RunProperties &run = pe.runs.front();

            const auto status = static_cast<ob::PlannerStatus::StatusType>(number(run, "status ENUM", 0.0));
            r.status = ob::PlannerStatus(status).asString();
            r.solved = flag(run, "solved BOOLEAN");
            r.validated = flag(run, "validated BOOLEAN");
            r.time = number(run, "time REAL", 0.0);
            r.firstSolution = std::numeric_limits<double>::quiet_NaN();
            if (r.solved)
            {
                const double first = pe.runsProgressData.empty() ? std::numeric_limits<double>::quiet_NaN()
                                                                 : firstFiniteCost(pe.runsProgressData.front());
                r.firstSolution = std::isnan(first) ? r.time : std::min(first, r.time);
            }
            r.sumLength = number(run, "sum path length REAL", std::numeric_limits<double>::quiet_NaN());
            r.makespan = number(run, "makespan REAL", std::numeric_limits<double>::quiet_NaN());
            r.flowtime = number(run, "flowtime REAL", std::numeric_limits<double>::quiet_NaN());
            r.delay = number(run, "delay REAL", std::numeric_limits<double>::quiet_NaN());
            r.minClearance = number(run, "min clearance REAL", std::numeric_limits<double>::quiet_NaN());
            r.waits = static_cast<std::size_t>(number(run, "waits INTEGER", 0.0));

            r.ompl.properties = run;
            r.ompl.common = pe.common;
            r.ompl.progressNames = pe.progressPropertyNames;
            if (!pe.runsProgressData.empty())
                r.ompl.progress = pe.runsProgressData.front();
            r.ompl.host = experiment.host;
            r.ompl.cpuInfo = experiment.cpuInfo;
            r.ompl.setupInfo = experiment.setupInfo;
            r.ompl.started =
                std::chrono::duration_cast<std::chrono::microseconds>(experiment.startTime.time_since_epoch()).count();
            r.ompl.duration = experiment.totalDuration;
            return r;
        }

        ComparisonManifest manifestOf(const std::vector<Scenario> &scenarios, const ComparisonSettings &settings)
        {
            ComparisonManifest m;
            for (const Scenario &s : scenarios)
                m.scenarios.push_back(s.name);
            m.planners = settings.planners;
            m.time = settings.timeLimit;
            m.runs = settings.runs;
            m.seed = settings.seed;
            m.maxStep = settings.problem.maxStep;
            m.goalTolerance = settings.problem.goalTolerance;
            m.simplify = settings.simplify;
            m.memory = settings.memoryLimit;
            return m;
        }

        /** The records of the file in cell order (the runner has checked they are all cells; a cut
            last line is not a record). */
        std::vector<RunRecord> savedRecords(const std::string &path, const std::vector<std::string> &keys)
        {
            std::map<std::string, RunRecord> byKey;
            for (const JsonLine &line : readJsonLines(path).lines)
            {
                RunRecord r = runRecordFromJson(line.text, path + ":" + std::to_string(line.number));
                std::string key = runKey(r.scenario, r.planner, r.run);
                byKey.emplace(std::move(key), std::move(r));
            }
            std::vector<RunRecord> records;
            for (const std::string &key : keys)
                if (auto it = byKey.find(key); it != byKey.end())
                    records.push_back(std::move(it->second));
            return records;
        }

        /** <scenario>.log, runs.csv and report.md from the records; returns the report. */
        std::string renderOutputs(const std::string &folder, const std::vector<Scenario> &scenarios,
                                  const ComparisonSettings &settings, const std::vector<RunRecord> &records,
                                  const std::string &command, const std::string &machine, std::size_t cells)
        {
            for (const Scenario &scenario : scenarios)
            {
                std::vector<const RunRecord *> runs;
                for (const RunRecord &r : records)
                    if (r.scenario == scenario.name)
                        runs.push_back(&r);
                if (runs.empty())
                    continue;
                LogExperiment experiment;
                experiment.name = scenario.name;
                experiment.parameters = {{"robots INTEGER", std::to_string(scenario.robots.size())},
                                         {"max_step REAL", text(settings.problem.maxStep)},
                                         {"goal_tolerance REAL", text(settings.problem.goalTolerance)},
                                         {"simplify BOOLEAN", settings.simplify ? "1" : "0"},
                                         {"junction_seed INTEGER", std::to_string(settings.seed)}};
                experiment.maxTime = settings.timeLimit;
                experiment.maxMemory = settings.memoryLimit;
                experiment.runCount = settings.runs;
                experiment.seed = static_cast<std::uint32_t>(settings.seed);
                writeFileAtomically((std::filesystem::path(folder) / (scenario.name + ".log")).string(),
                                    benchmarkLog(experiment, runs));
            }
            writeFileAtomically((std::filesystem::path(folder) / "runs.csv").string(), comparisonCsv(records));
            for (const std::string &s : scatterScenarios(records))
                writeFileAtomically((std::filesystem::path(folder) / scatterFile(s)).string(),
                                    comparisonScatter(records, s));
            ReportInfo info;
            info.command = command;
            for (const RunRecord &r : records)
                info.wallSeconds += r.wallTime; // over every invocation that added runs
            info.timeLimit = settings.timeLimit;
            info.runs = settings.runs;
            info.machine = machine;
            info.cells = cells;
            std::string report = comparisonMarkdown(records, info);
            writeFileAtomically((std::filesystem::path(folder) / "report.md").string(), report);
            return report;
        }
    } // namespace

    std::string comparisonFolderName(std::string name)
    {
        for (char &ch : name)
            if (!std::isalnum(static_cast<unsigned char>(ch)) &&
                std::string_view("._+=-").find(ch) == std::string_view::npos)
                ch = '_';
        return name;
    }

    std::string comparisonPlanPath(const std::string &folder, const std::string &scenario, const std::string &planner,
                                   unsigned int run)
    {
        return (std::filesystem::path(folder) / "plans" / comparisonFolderName(scenario) /
                comparisonFolderName(planner) / ("run-" + std::to_string(run)) / "solution.json")
            .string();
    }

    std::uint32_t omplCellSeed(std::uint64_t seed, const std::string &scenario, const std::string &planner,
                               unsigned int run)
    {
        // OMPL refuses 0; its seeds are 32 bits.
        return 1u + static_cast<std::uint32_t>(deriveSeed(seed, {hashName(scenario), hashName(planner), run}) %
                                               0xFFFFFFFFull);
    }

    ComparisonCells::ComparisonCells(std::vector<Scenario> scenarios, ComparisonSettings settings,
                                     const PlannerRegistry &planners, const Registry<Optimizer> *optimizers,
                                     std::string folder)
      : scenarios_(std::move(scenarios))
      , settings_(std::move(settings))
      , planners_(planners)
      , optimizers_(optimizers)
      , folder_(std::move(folder))
    {
        if (settings_.planners.empty())
            throw PlanningError("compare: no planners given");
        if (!(settings_.timeLimit > 0.0))
            throw PlanningError("compare: the time limit must be positive");
        if (settings_.runs == 0)
            throw PlanningError("compare: at least one run per planner");
        names_.resize(scenarios_.size());
        std::set<std::string> scenarioNames;
        for (std::size_t s = 0; s < scenarios_.size(); ++s)
        {
            if (!scenarioNames.insert(scenarios_[s].name).second)
                throw PlanningError("compare: scenario '" + scenarios_[s].name + "' is given twice");
            const CentralizedProblem problem(scenarios_[s], settings_.problem);
            const PlannerContext context{&problem, optimizers_};
            std::set<std::string> seen;
            for (const std::string &spec : settings_.planners)
            {
                names_[s].push_back(allocatePlanner(planners_, spec, context)->getName());
                if (!seen.insert(names_[s].back()).second)
                    throw PlanningError("compare: planner '" + names_[s].back() +
                                        "' is given twice; runs of one name would be merged");
            }
        }
        for (std::size_t s = 0; s < scenarios_.size(); ++s)
            for (std::size_t p = 0; p < settings_.planners.size(); ++p)
                for (unsigned int run = 0; run < settings_.runs; ++run)
                {
                    cells_.push_back({s, p, run});
                    keys_.push_back(runKey(scenarios_[s].name, names_[s][p], run));
                }
    }

    RunRecord ComparisonCells::recordOf(const Cell &c) const
    {
        RunRecord r;
        r.scenario = scenarios_[c.scenario].name;
        r.robots = scenarios_[c.scenario].robots.size();
        r.planner = names_[c.scenario][c.planner];
        r.spec = settings_.planners[c.planner];
        r.run = c.run;
        r.seed = deriveSeed(settings_.seed, {hashName(r.planner), c.run});
        r.omplSeed = omplCellSeed(settings_.seed, r.scenario, r.planner, c.run);
        r.timeLimit = settings_.timeLimit;
        return r;
    }

    std::string ComparisonCells::describe(std::size_t cell) const
    {
        const Cell &c = cells_[cell];
        return scenarios_[c.scenario].name + " " + names_[c.scenario][c.planner] + " run " + std::to_string(c.run + 1) +
               "/" + std::to_string(settings_.runs);
    }

    std::string ComparisonCells::recordKey(const std::string &line, const std::string &where)
    {
        const RunRecord r = runRecordFromJson(line, where);
        return runKey(r.scenario, r.planner, r.run);
    }

    void ComparisonCells::checkRecord(std::size_t cell, const std::string &line, const std::string &where)
    {
        const RunRecord r = runRecordFromJson(line, where);
        const RunRecord expected = recordOf(cells_[cell]);
        const std::string advice = "; use another --out folder, or remove this one to start over";
        if (r.spec != expected.spec)
            throw ComparisonError(where + ": run " + keys_[cell] + " was made with planner '" + r.spec +
                                  "', this comparison gives '" + expected.spec + "'" + advice);
        if (r.timeLimit != expected.timeLimit)
            throw ComparisonError(where + ": run " + keys_[cell] + " was made with --time " + text(r.timeLimit) +
                                  ", this comparison asks for --time " + text(expected.timeLimit) + advice);
        if (r.seed != expected.seed || r.omplSeed != expected.omplSeed)
            throw ComparisonError(where + ": run " + keys_[cell] + " was made with another --seed" + advice);
        ++recordsSeen_;
    }

    void ComparisonCells::ready()
    {
        const std::string path = comparisonManifestPath(folder_);
        const ComparisonManifest manifest = manifestOf(scenarios_, settings_);
        if (std::filesystem::exists(path))
            checkContinues(readComparisonManifest(path), manifest, folder_);
        else if (recordsSeen_ > 0)
            throw ComparisonError("compare: '" + folder_ + "' holds runs but no compare.json" +
                                  "; use another --out folder, or remove this one to start over");
        writeFileAtomically(path, toJson(manifest));
        ready_ = true;
    }

    std::string ComparisonCells::run(std::size_t cell)
    {
        const Cell &c = cells_[cell];
        {
            const std::lock_guard<std::mutex> guard(currentMutex_);
            current_ = describe(cell);
        }
        const auto started = std::chrono::steady_clock::now();
        const bool peakReset = resetPeakMemory();
        std::vector<RobotTrajectory> plan;
        RunRecord r = runCell(scenarios_[c.scenario], settings_.planners[c.planner], recordOf(c), settings_, planners_,
                              optimizers_, plan);
        r.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        r.peakMemory = peakReset ? peakMemoryMegabytes() : std::numeric_limits<double>::quiet_NaN();
        // The plan before the record: a record always has its plan (a kill in between re-runs the cell).
        const std::string planPath = comparisonPlanPath(folder_, r.scenario, r.planner, r.run);
        if (r.validated && !plan.empty())
        {
            Solution solution;
            solution.scenario = scenarios_[c.scenario];
            solution.feasible = true;
            solution.cost = r.sumLength;
            solution.robots = std::move(plan);
            solution.seeds = {{"planner", r.seed}, {"ompl", r.omplSeed}};
            solution.metrics = {{"time", r.time}, {"first_solution_time", r.firstSolution}};
            solution.extra = {{"kind", "compare"}, {"planner", r.planner}, {"spec", r.spec}, {"run", r.run}};
            writeFileAtomically(planPath, solutionToJson(solution).dump(1) + "\n");
        }
        else
            std::filesystem::remove(planPath);
        return toJsonLine(r);
    }

    std::string ComparisonCells::current() const
    {
        const std::lock_guard<std::mutex> guard(currentMutex_);
        return current_;
    }

    ComparisonSummary ComparisonCells::render(const std::string &resultsPath, const std::string &command,
                                              const std::string &machine) const
    {
        ComparisonSummary summary;
        summary.runs = savedRecords(resultsPath, keys_);
        summary.report = renderOutputs(folder_, scenarios_, settings_, summary.runs, command, machine, keys_.size());
        return summary;
    }

    ComparisonSummary runComparison(ComparisonCells &cells, const ComparisonRunOptions &options)
    {
        CellJob job;
        job.cells = cells.size();
        job.source = "this comparison";
        job.key = [&](std::size_t i) { return cells.key(i); };
        job.describe = [&](std::size_t i) { return cells.describe(i); };
        job.recordKey = &ComparisonCells::recordKey;
        job.checkRecord = [&](std::size_t i, const std::string &line, const std::string &where)
        { cells.checkRecord(i, line, where); };
        job.ready = [&] { cells.ready(); };
        job.run = [&](std::size_t i, CellWorker &) { return cells.run(i); };
        CellRunOptions run;
        run.jobs = options.jobs;
        if (options.timeLimit > 0.0)
        {
            // A run starts only when its own --time fits before the limit: every record is a whole
            // run, and the cells left are run by a new start.
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(options.timeLimit);
            const double perRun = cells.settings().timeLimit;
            run.mayStart = [deadline, perRun]
            { return std::chrono::steady_clock::now() + std::chrono::duration<double>(perRun) <= deadline; };
        }
        if (options.progress)
            run.progress = [&](const CellProgress &p)
            { options.progress(p.cellsSkipped + p.cellsDone, p.cellsTotal, cells.current()); };
        CellRunSummary done;
        try
        {
            done = runCells(cells.folder(), job, run);
        }
        catch (const RunnerError &e)
        {
            if (cells.isReady()) // the folder is this comparison's: render what was saved
                cells.render(resultsFilePath(cells.folder()), options.command, options.machine);
            throw ComparisonError(e.what());
        }
        ComparisonSummary summary = cells.render(done.resultsPath, options.command, options.machine);
        summary.cells = done.cells;
        summary.skipped = done.skipped;
        summary.notStarted = done.notStarted;
        return summary;
    }
} // namespace junction::planners
