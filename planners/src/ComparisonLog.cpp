#include "junction/planners/ComparisonLog.h"

#include <algorithm>
#include <chrono>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <sstream>

namespace junction::planners
{
    namespace ot = ompl::tools;

    namespace
    {
        /** A Benchmark whose recorded data is set, not collected, so that OMPL's own writer writes it. */
        class RecordedBenchmark : public ot::Benchmark
        {
        public:
            RecordedBenchmark(ompl::geometric::SimpleSetup &setup, ot::Benchmark::CompleteExperiment experiment)
              : ot::Benchmark(setup)
            {
                exp_ = std::move(experiment);
            }
        };

        /** Benchmark's setup text is SimpleSetup::print and then, under this header, each planner's
            properties: the problem of the first run, and the planners' parts of their first runs. */
        const std::string kPlannersHeader = "Properties of benchmarked planners:\n";

        std::string joinedSetupInfo(const std::vector<const RunRecord *> &runs)
        {
            const std::string &first = runs.front()->ompl.setupInfo;
            const std::size_t header = first.find(kPlannersHeader);
            if (header == std::string::npos)
                return first;
            std::string text = first.substr(0, header + kPlannersHeader.size());
            std::vector<std::string> planners;
            for (const RunRecord *r : runs)
            {
                if (std::find(planners.begin(), planners.end(), r->planner) != planners.end())
                    continue;
                planners.push_back(r->planner);
                const std::size_t at = r->ompl.setupInfo.find(kPlannersHeader);
                if (at != std::string::npos)
                    text += r->ompl.setupInfo.substr(at + kPlannersHeader.size());
            }
            return text;
        }
    } // namespace

    std::string benchmarkLog(const LogExperiment &experiment, const std::vector<const RunRecord *> &runs)
    {
        if (runs.empty())
            return {};
        ot::Benchmark::CompleteExperiment exp;
        exp.name = experiment.name;
        exp.parameters = experiment.parameters;
        exp.maxTime = experiment.maxTime;
        exp.maxMem = experiment.maxMemory;
        exp.runCount = experiment.runCount;
        exp.seed = experiment.seed;
        exp.host = runs.front()->ompl.host;
        exp.cpuInfo = runs.front()->ompl.cpuInfo;
        exp.setupInfo = joinedSetupInfo(runs);
        std::int64_t started = runs.front()->ompl.started;
        exp.totalDuration = 0.0;
        for (const RunRecord *r : runs)
        {
            started = std::min(started, r->ompl.started);
            exp.totalDuration += r->ompl.duration;
            // Benchmark names a planner's experiment after its setup's kind.
            const std::string name = "geometric_" + r->planner;
            auto it = std::find_if(exp.planners.begin(), exp.planners.end(),
                                   [&](const ot::Benchmark::PlannerExperiment &p) { return p.name == name; });
            if (it == exp.planners.end())
            {
                exp.planners.emplace_back();
                it = std::prev(exp.planners.end());
                it->name = name;
                it->common = r->ompl.common;
                it->progressPropertyNames = r->ompl.progressNames;
            }
            it->runs.push_back(r->ompl.properties);
            if (!it->progressPropertyNames.empty())
                it->runsProgressData.push_back(r->ompl.progress);
        }
        exp.startTime = ompl::time::point(std::chrono::microseconds(started));

        // The writer never looks at the setup; Benchmark's constructor just wants one.
        ompl::geometric::SimpleSetup unused(std::make_shared<ompl::base::RealVectorStateSpace>(1));
        const RecordedBenchmark benchmark(unused, std::move(exp));
        std::ostringstream out;
        benchmark.saveResultsToStream(out);
        return out.str();
    }
} // namespace junction::planners
