#include "junction/problems/lattice/LatticeReport.h"

#include "junction/framework/AtomicFile.h"
#include "junction/framework/PngExport.h"
#include "junction/framework/Spec.h"
#include "junction/planners/lattice/LatticePicture.h"
#include "junction/planners/scenario/SolutionPictures.h"
#include "junction/planners/scenario/Svg.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace junction::problems
{
    namespace
    {
        using planners::RobotTrajectory;

        struct Replay
        {
            const RunRecord *record = nullptr;
            LatticePlan plan;
        };

        /** Fig. 7: every replayed run's paths in robot colours, the best run drawn on top, thicker. */
        std::string overlayPicture(const planners::Scenario &s, const std::vector<Replay> &replays, std::size_t best,
                                   const std::string &title)
        {
            const double scale = planners::pictureScale(s.map, 640.0);
            planners::SvgCanvas canvas(s.map.width, s.map.height, scale, 12.0, 24.0);
            canvas.title(title, 13.0);
            planners::drawMap(canvas, s.map);
            auto paths = [&](const std::vector<RobotTrajectory> &trajectories, double width, double opacity)
            {
                for (std::size_t i = 0; i < trajectories.size(); ++i)
                {
                    std::vector<planners::Vec2> points;
                    for (const auto &w : trajectories[i].waypoints)
                        points.push_back({w.pose.x, w.pose.y});
                    canvas.polyline(points, {"none", planners::robotColour(i), width, opacity, ""});
                }
            };
            for (std::size_t k = 0; k < replays.size(); ++k)
                if (k != best)
                    paths(replays[k].plan.trajectories, 1.2, 0.35);
            paths(replays[best].plan.trajectories, 2.4, 0.95);
            planners::drawStartsAndGoals(canvas, s);
            return canvas.str();
        }
    } // namespace

    std::string latticeFigures(const std::string &reportFolder, const ResultsSet &results, std::size_t problem,
                               const Registry<Problem> &problems)
    {
        const Spec spec = parseSpec(results.problems[problem]);
        if (spec.name != "lattice" || results.optimizers.empty())
            return {};
        const auto instance = problems.create(spec);
        auto *lattice = dynamic_cast<LatticeRoadmapProblem *>(instance.get());
        if (!lattice)
            return {};
        const planners::Scenario &scenario = lattice->planner().scenario();
        const std::string stem = "figures/instance-" + std::to_string(problem + 1);
        std::ostringstream md;

        planners::SvgCanvas map = planners::drawScenario(scenario, 520.0);
        map.save(reportFolder + "/" + stem + "-map.svg");
        writePngBeside(reportFolder + "/" + stem + "-map.svg");
        md << "![Instance " << problem + 1 << ": map, starts (filled), goals (outlined), reference paths (dashed)]("
           << stem << "-map.svg)\n\n"
           << "Instance " << problem + 1 << " (`" << scenario.name << "`, " << scenario.robots.size()
           << " robots): map, starts (filled), goals (outlined) and reference paths (dashed) (Fig. 6).\n\n";

        // Sum of path lengths against makespan of every optimizer's feasible runs (their best evaluations).
        std::vector<planners::ScatterSeries> series;
        std::size_t points = 0;
        for (std::size_t o = 0; o < results.optimizers.size(); ++o)
        {
            planners::ScatterSeries s{results.optimizers[o], {}};
            for (const RunRecord &r : results.runs[problem][o])
            {
                const auto length = r.metrics.find("sum_length"), makespan = r.metrics.find("makespan");
                if (r.feasible && length != r.metrics.end() && makespan != r.metrics.end())
                    s.points.push_back({length->second, makespan->second});
            }
            points += s.points.size();
            series.push_back(std::move(s));
        }
        if (points > 0)
        {
            writeFileAtomically(reportFolder + "/" + stem + "-length-makespan.svg",
                                planners::scatterPicture(scenario.name + ": sum of path lengths against makespan",
                                                         "sum of path lengths", "makespan", series));
            md << "![Sum of path lengths against makespan](" << stem << "-length-makespan.svg)\n\n"
               << "Sum of path lengths against makespan of the best point of every feasible run, one colour per "
                  "optimizer.\n\n";
        }

        // Replay the first optimizer's feasible runs at their best x with their problem seed: the same
        // evaluation as in the study, so the pictures show exactly the solutions that were scored.
        const std::string &label = results.optimizers[0];
        std::vector<Replay> replays;
        std::size_t mismatches = 0;
        for (const RunRecord &r : results.runs[problem][0])
        {
            if (!r.feasible)
                continue;
            lattice->setRunSeed(r.problemSeed);
            Replay replay{&r, lattice->plan(r.bestX)};
            const double tolerance = 1e-9 * std::max(1.0, std::fabs(r.bestCost));
            if (!replay.plan.solved || std::fabs(replay.plan.cost - r.bestCost) > tolerance)
            {
                ++mismatches;
                continue;
            }
            replays.push_back(std::move(replay));
        }
        const std::size_t runs = results.runs[problem][0].size();
        if (replays.empty())
        {
            md << "No feasible run of " << label << " on this instance" << (mismatches ? " could be replayed" : "")
               << ": no trajectory figures.\n\n";
            return md.str();
        }
        const auto best = std::size_t(std::min_element(replays.begin(), replays.end(),
                                                       [](const Replay &a, const Replay &b)
                                                       { return a.record->bestCost < b.record->bestCost; }) -
                                      replays.begin());

        std::ostringstream title;
        title << label << ": " << replays.size() << " feasible runs of " << runs << ", best cost " << std::fixed
              << std::setprecision(2) << replays[best].record->bestCost;
        writeFileAtomically(reportFolder + "/" + stem + "-trajectories.svg",
                            overlayPicture(scenario, replays, best, title.str()));
        std::vector<const planners::LatticeRoadmap *> roadmaps;
        for (const auto &g : replays[best].plan.roadmaps)
            roadmaps.push_back(g.get());
        writeFileAtomically(reportFolder + "/" + stem + "-lattice.svg",
                            planners::latticePicture(scenario, roadmaps,
                                                     label + ", best run " + std::to_string(replays[best].record->run) +
                                                         ": lattice roadmaps G_i",
                                                     520.0));
        writeFileAtomically(reportFolder + "/" + stem + "-snapshots.svg",
                            planners::snapshotPicture(scenario, replays[best].plan.trajectories, 8, 4, 300.0));
        for (const char *picture : {"-trajectories.svg", "-lattice.svg", "-snapshots.svg"})
            writePngBeside(reportFolder + "/" + stem + picture);

        md << "![" << label << " trajectories](" << stem << "-trajectories.svg)\n\n"
           << "Trajectories of the " << replays.size() << " feasible runs of " << label << " out of " << runs
           << " (thin), the best run on top (thick), in robot colours (Fig. 7). Each run was replayed at its "
              "recorded best x with its problem seed and reproduced its recorded cost"
           << (mismatches ? " (" + std::to_string(mismatches) + " feasible runs did not and are left out)" : "")
           << ".\n\n"
           << "![Lattice roadmaps of the best run](" << stem << "-lattice.svg)\n\n"
           << "![Snapshots of the best run](" << stem << "-snapshots.svg)\n\n"
           << "The best run's lattice roadmaps, and eight snapshots of its trajectories from start to end "
              "(Fig. 8).\n\n";
        return md.str();
    }
} // namespace junction::problems
