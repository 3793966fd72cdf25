#include "junction/planners/OptimizerPlanner.h"

#include "junction/framework/ObservedProblem.h"
#include "junction/planners/CentralizedPlanning.h"

#include <limits>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <sstream>
#include <stdexcept>

namespace junction::planners
{
    namespace ob = ompl::base;

    /** The lattice problem behind the evaluation boundary: refuses evaluations once the
        termination condition fires (as a spent budget, so the optimizer stops normally) and keeps
        the composite path of the best feasible evaluation. */
    class OptimizerPlanner::BoundedProblem : public Problem
    {
    public:
        BoundedProblem(OptimizerPlanner &owner, const ob::PlannerTerminationCondition &ptc)
          : owner_(owner)
          , ptc_(ptc)
        {
        }

        std::string name() const override
        {
            return owner_.problem_->name();
        }
        const Bounds &bounds() const override
        {
            return owner_.problem_->bounds();
        }
        ThreadSafety threadSafety() const override
        {
            return ThreadSafety::None;
        }
        Evaluation evaluate(std::span<const double> x) const override
        {
            if (ptc_())
                throw BudgetExhausted(owner_.getName() + ": planner time is up");
            const LatticePlan plan = owner_.problem_->plan(x);
            Evaluation e = owner_.problem_->grade(plan);
            ++owner_.evaluations_;
            if (e.feasible && e.cost < owner_.bestCost_.load())
            {
                std::lock_guard<std::mutex> lock(owner_.bestMutex_);
                owner_.bestX_.assign(x.begin(), x.end());
                owner_.bestSteps_ = plan.steps;
                owner_.bestCost_ = e.cost;
            }
            return e;
        }

    private:
        OptimizerPlanner &owner_;
        const ob::PlannerTerminationCondition &ptc_;
    };

    OptimizerPlanner::OptimizerPlanner(const ob::SpaceInformationPtr &si, const Scenario &scenario,
                                       OptimizerPtr optimizer, const ParamSet &problemParams)
      : ob::Planner(si, (optimizer ? optimizer->name() : std::string("?")) + "+dRRT*")
      , optimizer_(std::move(optimizer))
      , bestCost_(std::numeric_limits<double>::infinity())
    {
        if (!optimizer_)
            throw std::invalid_argument("optimizer planner: no optimizer");
        problem_ = std::make_unique<LatticeRoadmapProblem>(scenario, problemParams);
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = true;
        declareParam<unsigned int>("fes", this, &OptimizerPlanner::setBudget, &OptimizerPlanner::getBudget,
                                   "1:1:100000000");
        addPlannerProgressProperty("best cost REAL",
                                   [this]
                                   {
                                       std::ostringstream out;
                                       out << bestCost();
                                       return out.str();
                                   });
        addPlannerProgressProperty("evaluations INTEGER", [this] { return std::to_string(evaluations()); });
    }

    OptimizerPlanner::~OptimizerPlanner() = default;

    void OptimizerPlanner::setBudget(unsigned int fes)
    {
        if (fes == 0)
            throw std::invalid_argument(getName() + ": fes must be >= 1");
        budget_ = fes;
    }

    std::vector<double> OptimizerPlanner::bestX() const
    {
        std::lock_guard<std::mutex> lock(bestMutex_);
        return bestX_;
    }

    void OptimizerPlanner::clear()
    {
        ob::Planner::clear();
        std::lock_guard<std::mutex> lock(bestMutex_);
        evaluations_ = 0;
        bestCost_ = std::numeric_limits<double>::infinity();
        bestX_.clear();
        bestSteps_.clear();
    }

    ob::PlannerStatus OptimizerPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        const Scenario &s = problem_->planner().scenario();
        const std::vector<Pose> starts = startPoses(s), goals = goalPoses(s);
        const ob::State *start = pis_.nextStart();
        if (start == nullptr || !atPoses(start, starts))
        {
            OMPL_ERROR("%s: the start state is not the scenario's start", getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        ob::ScopedState<> goal(si_);
        setCompositePoses(goal.get(), goals);
        if (!pdef_->getGoal()->isSatisfied(goal.get()))
        {
            OMPL_ERROR("%s: the scenario's goal does not satisfy the problem's goal", getName().c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        clear();
        problem_->setRunSeed(seed_);
        BoundedProblem bounded(*this, ptc);
        ObservedProblem observed(bounded, budget_);
        Rng rng(seed_);
        optimizer_->minimize(observed, rng);

        std::lock_guard<std::mutex> lock(bestMutex_);
        if (bestSteps_.empty())
            return ptc() ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
        auto path = std::make_shared<ompl::geometric::PathGeometric>(compositePath(si_, bestSteps_));
        pdef_->addSolutionPath(path, false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
    }

    void OptimizerPlanner::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        data.properties["evaluations INTEGER"] = std::to_string(evaluations());
    }
} // namespace junction::planners
