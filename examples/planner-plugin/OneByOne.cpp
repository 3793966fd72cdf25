// "example.one-by-one": the simplest coordinated plan, registered from a plugin. The robots drive
// straight from start to goal one at a time, in scenario order (or reversed), while every other
// robot stands still; each composite motion is checked by the problem's motion validator, so the
// planner reports failure instead of a colliding path. A baseline, not a good planner: its makespan
// is the sum of the robots' travel times.

#include <junction/framework/Plugin.h>
#include <junction/planners/PlannerRegistry.h>
#include <junction/planners/StateSpaces.h>
#include <ompl/geometric/PathGeometric.h>

namespace
{
    namespace ob = ompl::base;
    namespace jp = junction::planners;

    class OneByOne : public ob::Planner
    {
    public:
        OneByOne(const ob::SpaceInformationPtr &si, std::vector<jp::Pose> starts, std::vector<jp::Pose> goals,
                 bool reversed)
          : ob::Planner(si, "example.one-by-one")
          , starts_(std::move(starts))
          , goals_(std::move(goals))
          , reversed_(reversed)
        {
        }

        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override
        {
            checkValidity();
            auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
            std::vector<jp::Pose> poses = starts_;
            ob::State *state = si_->allocState();
            jp::setCompositePoses(state, poses);
            path->append(state);
            for (std::size_t k = 0; k < poses.size(); ++k)
            {
                if (ptc())
                    break;
                const std::size_t i = reversed_ ? poses.size() - 1 - k : k;
                poses[i] = goals_[i];
                jp::setCompositePoses(state, poses);
                if (!si_->checkMotion(path->getState(path->getStateCount() - 1), state))
                {
                    si_->freeState(state);
                    return ob::PlannerStatus::TIMEOUT; // no valid plan of this shape
                }
                path->append(state);
            }
            si_->freeState(state);
            if (path->getStateCount() != poses.size() + 1)
                return ob::PlannerStatus::TIMEOUT;
            pdef_->addSolutionPath(path, false, 0.0, getName());
            return ob::PlannerStatus::EXACT_SOLUTION;
        }

    private:
        std::vector<jp::Pose> starts_, goals_;
        bool reversed_;
    };

    class OneByOneFactory : public jp::PlannerFactory
    {
    public:
        static junction::ParamSet parameters()
        {
            junction::ParamSet p;
            p.declareChoice("order", "scenario", {"scenario", "reversed"}, "which robot drives first");
            return p;
        }

        using PlannerFactory::PlannerFactory;

        ob::PlannerPtr allocate(const jp::PlannerContext &context) const override
        {
            const jp::Scenario &s = context.problem->scenario();
            return std::make_shared<OneByOne>(context.problem->spaceInformation(), jp::startPoses(s), jp::goalPoses(s),
                                              params_.choice("order") == "reversed");
        }
    };
} // namespace

JUNCTION_PLUGIN(registries)
{
    registries.get<jp::PlannerFactory>().add<OneByOneFactory>(
        "example.one-by-one", "[plugin] robots drive straight to their goals one at a time, the others wait");
}
