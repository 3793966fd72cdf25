#pragma once
// The paper's whole pipeline as one OMPL planner (Parque, Eq. 1): a registered optimizer searches
// x = (b_1, h_1, ..., b_N, h_N), each evaluation builds the lattice roadmaps and runs dRRT* on
// them (LatticeRoadmapProblem), and the best validated solution is the planner's path. Anytime:
// the best cost so far is a progress property, the run ends when the budget is spent or the
// termination condition fires (checked before every evaluation; one evaluation may finish).

#include "junction/framework/Optimizer.h"
#include "junction/planners/PlannerFailure.h"
#include "junction/planners/PlannerRegistry.h"
#include "junction/planners/SeededPlanner.h"
#include "junction/planners/scenario/Scenario.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <ompl/base/Planner.h>

namespace junction::problems
{
    class OptimizerPlanner : public ompl::base::Planner, public planners::SeededPlanner, public planners::PlannerFailure
    {
    public:
        /** `si` is the composite space; `problemParams` are LatticeRoadmapProblem::parameters() with
            any values set (dRRT* iterations per evaluation, bounds of b and h, ...). The planner's
            name is "<optimizer>+dRRT*". */
        OptimizerPlanner(const ompl::base::SpaceInformationPtr &si, const planners::Scenario &scenario,
                         OptimizerPtr optimizer, const ParamSet &problemParams);
        ~OptimizerPlanner() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** Evaluation budget (MaxFEs) of one solve. */
        void setBudget(unsigned int fes);
        unsigned int getBudget() const
        {
            return budget_;
        }
        /** Run seed of the optimizer and of the problem's dRRT* streams. */
        void setSeed(std::uint64_t seed) override
        {
            seed_ = seed;
        }
        std::uint64_t getSeed() const
        {
            return seed_;
        }

        const Optimizer &optimizer() const
        {
            return *optimizer_;
        }
        /** After solve: evaluations done, and the best feasible x and cost (+inf when none). */
        std::size_t evaluations() const
        {
            return evaluations_.load();
        }
        double bestCost() const
        {
            return bestCost_.load();
        }
        std::vector<double> bestX() const;

    private:
        OptimizerPtr optimizer_;
        std::unique_ptr<LatticeRoadmapProblem> problem_;
        unsigned int budget_ = 300;
        std::uint64_t seed_ = 1;

        std::atomic<std::size_t> evaluations_{0};
        std::atomic<double> bestCost_;
        mutable std::mutex bestMutex_;
        std::vector<double> bestX_;
    };

    /** Registers `OptimizerPlanner` (optimizer=<a registered name>, default rades) and the paper's
        `RADES+dRRT*`: parameters fes (evaluation budget), optimizer, and the lattice problem's
        (iterations, b_min, ..., fast_waiting; max_step defaults to the centralized problem's). */
    void registerOptimizerPlanners(planners::PlannerRegistry &registry, const Registry<Optimizer> &optimizers);
} // namespace junction::problems
