#include "junction/problems/lattice/OptimizerPlanner.h"

#include "junction/framework/ObservedProblem.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/scenario/PlanningError.h"
#include "junction/problems/lattice/Solve.h"

#include <algorithm>
#include <iomanip>
#include <limits>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <sstream>
#include <stdexcept>

namespace junction::problems
{
    using namespace planners;
    namespace ob = ompl::base;

    OptimizerPlanner::OptimizerPlanner(const ob::SpaceInformationPtr &si, const Scenario &scenario,
                                       OptimizerPtr optimizer, const ParamSet &problemParams)
      : ob::Planner(si, (optimizer ? optimizer->name() : std::string("?")) + "+dRRT*")
      , optimizer_(std::move(optimizer))
      , bestCost_(std::numeric_limits<double>::infinity())
    {
        if (!optimizer_)
            throw PlanningError("optimizer planner: no optimizer");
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
            throw PlanningError(getName() + ": fes must be >= 1");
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
    }

    ob::PlannerStatus OptimizerPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    try
    {
        checkValidity();
        failure_.clear();
        const Scenario &s = problem_->planner().scenario();
        if (const auto refused = checkScenarioEnds(*this, pis_.nextStart(), startPoses(s), goalPoses(s)))
            return *refused;
        clear();
        SolveSettings settings;
        settings.budget = budget_;
        settings.seed = seed_;
        settings.stop = [&ptc] { return ptc(); };
        settings.listener = [this](const ObservedProblem &p)
        {
            evaluations_ = p.evaluations();
            if (p.best().feasible)
                bestCost_ = p.bestCost();
        };
        const SolveResult solved = problems::solve(*problem_, *optimizer_, settings);

        std::lock_guard<std::mutex> lock(bestMutex_);
        if (!solved.feasible)
            return ptc() ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
        bestX_ = solved.optimization.x;
        auto path = sharedCompositePath(si_, solved.plan.steps);
        pdef_->addSolutionPath(path, false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
    }
    catch (...) // an exception must not leave solve() (PlannerFailure.h)
    {
        return crashed(getName());
    }

    void OptimizerPlanner::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        data.properties["evaluations INTEGER"] = std::to_string(evaluations());
    }

    namespace
    {
        /** The lattice problem's parameters without the scenario (the planner's problem gives it). */
        void declareProblem(ParamSet &p)
        {
            const ParamSet problem = LatticeRoadmapProblem::parameters();
            for (const ParamSpec &spec : problem.specs())
                if (spec.name != "scenario")
                    p.declare(spec);
        }

        class OptimizerPlannerFactory : public PlannerFactory
        {
        public:
            OptimizerPlannerFactory(const ParamSet &params, const Registry<Optimizer> &optimizers)
              : PlannerFactory(params)
              , optimizers_(optimizers)
            {
            }

            ob::PlannerPtr allocate(const PlannerContext &context) const override
            {
                ParamSet problem = LatticeRoadmapProblem::parameters();
                problem.setOwner(params_.owner());
                // The problem's resolution, in full: std::to_string would round it to six decimals.
                std::ostringstream maxStep;
                maxStep << std::setprecision(17) << context.problem->settings().maxStep;
                problem.set("max_step", maxStep.str());
                for (const auto &[key, value] : params_.values())
                    if (problem.contains(key) && params_.text(key) != defaultText(key))
                        problem.set(key, value);
                auto planner =
                    std::make_shared<OptimizerPlanner>(context.problem->spaceInformation(), context.problem->scenario(),
                                                       optimizers_.create(params_.choice("optimizer")), problem);
                planner->setBudget(static_cast<unsigned int>(params_.integer("fes")));
                planner->setName(params_.owner());
                return planner;
            }

        private:
            std::string defaultText(const std::string &key) const
            {
                for (const ParamSpec &spec : params_.specs())
                    if (spec.name == key)
                        return spec.defaultValue;
                return {};
            }

            const Registry<Optimizer> &optimizers_;
        };
    } // namespace

    void registerOptimizerPlanners(PlannerRegistry &registry, const Registry<Optimizer> &optimizers)
    {
        const auto schema = [&optimizers]
        {
            ParamSet p;
            std::vector<std::string> names;
            for (const auto *entry : optimizers.entries())
                names.push_back(entry->name);
            if (names.empty())
                names.push_back("rades"); // create() then says that no optimizer is registered
            const bool hasRades = std::find(names.begin(), names.end(), "rades") != names.end();
            p.declareChoice("optimizer", hasRades ? "rades" : names.front(), names,
                            "registered optimizer searching x = (b_i, h_i)");
            p.declareInteger("fes", 300, 1, 100000000, "evaluation budget (MaxFEs) of one solve");
            declareProblem(p);
            return p;
        };
        const auto build = [&optimizers](const ParamSet &params)
        { return std::make_unique<OptimizerPlannerFactory>(params, optimizers); };
        registry.add("OptimizerPlanner",
                     "[junction] an optimizer over the lattices x = (b_i, h_i), dRRT* per evaluation", schema, build);
        if (optimizers.contains("rades"))
            registry.add("RADES+dRRT*", "[junction] the paper's pipeline: OptimizerPlanner with optimizer=rades",
                         schema, build, {{"optimizer", "rades"}});
    }
} // namespace junction::problems
