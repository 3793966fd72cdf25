#pragma once
// The paper's black-box problem (Parque, Eq. 1): x = (b_1, h_1, ..., b_N, h_N) -> lattice roadmaps
// -> dRRT* on their tensor product -> trajectories -> independent validator -> sum of path lengths.

#include "junction/framework/Params.h"
#include "junction/framework/Problem.h"
#include "junction/framework/Registry.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/DrrtStar.h"
#include "junction/planners/lattice/LatticeRoadmap.h"
#include "junction/planners/scenario/ObstacleMap.h"
#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Trajectory.h"
#include "junction/planners/scenario/Validator.h"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace junction::problems
{
    /** dRRT*'s knobs for one evaluation: DrrtStar::parameters()'s defaults, but a budget of 500
        iterations (the lattice problem's default). */
    struct LatticePipelineSettings
    {
        unsigned int iterations = 500; // dRRT* iteration budget per evaluation
        double goalBias = planners::DrrtStar::parameters().real("goal_bias");
        bool fastWaiting = planners::DrrtStar::parameters().boolean("fast_waiting");
        /** Resolution of the conservative checks: largest displacement of a footprint point
            between two samples, for robot-map edge checks and robot-robot steps alike. */
        double maxStep = planners::DrrtStar::parameters().real("max_step");
        /** What f measures (objective, w); time objectives execute the plan retimed. */
        planners::Objective objective;
        /** dRRT*'s first incumbent: "auto", "none" or "pp" (DrrtStar::setSeedPlanner). */
        std::string seed = "auto";

        /** From the values of DrrtStar::parameters() (or of a ParamSet that includes them). */
        static LatticePipelineSettings fromParams(const ParamSet &params);
    };

    /** Everything one planning run produced; the roadmaps are kept for pictures. */
    struct LatticePlan
    {
        planners::Lattices roadmaps;
        /** False when some robot's lattice does not connect its start to its goal. */
        bool connected = true;
        bool solved = false;            // dRRT* returned a path and the validator accepted it
        double cost = 0.0;              // the objective's value when solved (length: sum of path lengths)
        double freeFlow = 0.0;          // sum_i (reference route of i) / v_i, the baseline of delay
        bool retimed = false;           // the trajectories are the retimed execution (time objectives)
        planners::CompositePoses steps; // composite poses of the path, start to goal
        std::vector<planners::RobotTrajectory> trajectories;
        planners::ValidationReport validation;
        planners::DrrtProgress progress;
        unsigned int iterations = 0;
        unsigned int firstSolutionIteration = 0; // 0: no solution
        std::size_t treeSize = 0;
        double lowerBound = 0.0;
        planners::DrrtSeedOutcome seed;     // seed=pp: what prioritized planning gave
        bool seedPlanWon = false;           // the trajectories are the seed planner's own plan
        std::size_t finalRunsTightened = 0; // robots sped up by tightenFinalRuns (a run's final plan)
        planners::CompositeConflicts::Stats conflicts;
        double seconds = 0.0; // wall time of plan(), lattices included
        double latticeSeconds = 0.0;
        double searchSeconds = 0.0;
        double validationSeconds = 0.0;
    };

    /** The lattice planning pipeline for one x; shared by the problem and `junction solve`. */
    class LatticePipeline
    {
    public:
        LatticePipeline(planners::Scenario scenario, LatticePipelineSettings settings);
        ~LatticePipeline();

        const planners::Scenario &scenario() const
        {
            return problem_->scenario();
        }
        /** The OMPL problem of the scenario that dRRT* plans on. */
        const planners::CentralizedProblem &problem() const
        {
            return *problem_;
        }
        const LatticePipelineSettings &settings() const
        {
            return settings_;
        }
        const std::vector<planners::ReferencePath> &references() const
        {
            return references_;
        }
        /** sum_i (length of robot i's reference route) / v_i: the baseline of `delay`. It does not
            depend on x, so that the optimizer cannot lower the delay by choosing lattices whose
            shortest paths are long (docs/planning.md, "Objectives"). */
        double freeFlow() const
        {
            return freeFlow_;
        }
        /** x = (b_1, h_1, ..., b_N, h_N); seed feeds dRRT*'s random stream. Thread-safe. */
        LatticePlan plan(std::span<const double> x, std::uint64_t seed) const;
        /** Time objectives, on a run's final plan only (not in every evaluation, so that the
            optimizer's search is unchanged): the final runs of its robots at full speed where the
            validator accepts them and the objective gains (FinalRuns.h; prioritized planning rounds
            every edge up to its time step, so its kept plans drive below their speed). Updates
            trajectories, steps, validation and cost; returns how many robots were sped up. */
        std::size_t tightenFinalRuns(LatticePlan &plan) const;

    private:
        LatticePipelineSettings settings_;
        std::vector<planners::ReferencePath> references_;
        double freeFlow_ = 0.0;
        std::unique_ptr<planners::CentralizedProblem> problem_;
    };

    /** The registry problem `lattice`: f(x) = sum_i L(P_i) (or the chosen time objective) when
        dRRT* finds a solution that the validator accepts; otherwise a penalty above every feasible
        cost that grades the failure (docs/planning.md, "Penalty"). Deterministic in (run seed, x): dRRT* is seeded with
        deriveSeed(run seed, bits of x). evaluate() builds all its state locally, so concurrent
        calls on one object are safe (ThreadSafety::Constant). */
    class LatticeRoadmapProblem : public Problem
    {
    public:
        static ParamSet parameters();
        explicit LatticeRoadmapProblem(const ParamSet &params);
        /** For a scenario that is not built in (a file given to `junction solve`). */
        LatticeRoadmapProblem(planners::Scenario scenario, const ParamSet &params);

        std::string name() const override
        {
            return name_;
        }
        const Bounds &bounds() const override
        {
            return bounds_;
        }
        Evaluation evaluate(std::span<const double> x) const override;
        ThreadSafety threadSafety() const override
        {
            return ThreadSafety::Constant;
        }
        void setRunSeed(std::uint64_t seed) override
        {
            runSeed_ = seed;
        }
        std::uint64_t runSeed() const
        {
            return runSeed_;
        }

        /** The planner seed of an evaluation at x. */
        std::uint64_t plannerSeed(std::span<const double> x) const;
        /** Runs the pipeline at x with the evaluation's seed (same result as evaluate). */
        LatticePlan plan(std::span<const double> x) const;
        const LatticePipeline &planner() const
        {
            return *planner_;
        }
        /** Every feasible cost is below this; penalties are at least this. */
        double penaltyBase() const
        {
            return penaltyBase_;
        }
        /** Cost of a plan as evaluate() grades it. */
        Evaluation grade(const LatticePlan &plan) const;

    private:
        std::string name_;
        std::unique_ptr<LatticePipeline> planner_;
        Bounds bounds_;
        double penaltyBase_ = 0.0;
        double referenceTotal_ = 0.0;
        std::uint64_t runSeed_ = 1;
    };

    /** Registers `lattice` (scenario=<built-in name>, planner settings, bounds). */
    void registerPlanningProblems(Registry<Problem> &registry);
} // namespace junction::problems
