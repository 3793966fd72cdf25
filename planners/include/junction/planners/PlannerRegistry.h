#pragma once
// Planners by name, in a Registry like optimizers and problems: OMPL's geometric planners and
// Junction's (dRRT* and prioritized planning on default lattices; the optimizer planners register
// themselves from problems/lattice, plugins through PluginRegistries::get<PlannerFactory>()).
// Every parameter is a declared ParamSet entry, validated before any planner is made; an OMPL
// planner's entries are read off its own ompl::base::ParamSet (names, defaults, suggested ranges).

#include "junction/framework/Optimizer.h"
#include "junction/framework/Registry.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/SeededPlanner.h"

#include <cstdint>
#include <ompl/base/Planner.h>
#include <string>

namespace junction::planners
{
    struct PlannerContext
    {
        const CentralizedProblem *problem = nullptr;
        /** Needed by the optimizer planners only. */
        const Registry<Optimizer> *optimizers = nullptr;
    };

    /** What the registry makes from a spec: validated parameters, and the planner they describe on
        a given problem. */
    class PlannerFactory
    {
    public:
        explicit PlannerFactory(ParamSet params)
          : params_(std::move(params))
        {
        }
        virtual ~PlannerFactory() = default;

        virtual ompl::base::PlannerPtr allocate(const PlannerContext &context) const = 0;

        const ParamSet &params() const
        {
            return params_;
        }

    protected:
        ParamSet params_;
    };

    using PlannerRegistry = Registry<PlannerFactory>;

    /** OMPL's 33 geometric planners, each with OMPL's defaults. */
    void registerOmplPlanners(PlannerRegistry &registry);
    /** dRRT* and prioritized planning (PP, prioritized) on default lattices (base, height). */
    void registerLatticePlanners(PlannerRegistry &registry);
    /** Both of the above: every planner of this layer (the optimizer planners register from
        problems/lattice, registerOptimizerPlanners). */
    void registerBuiltinPlanners(PlannerRegistry &registry);

    /** The ParamSet of an OMPL planner's declared parameters: booleans for "0,1" suggestions,
        choices for comma lists, integers or reals otherwise, ranged by the suggestion's ends. */
    ParamSet omplParameters(const ompl::base::ParamSet &params);
    /** Pushes the values of `params` that differ from the planner's own into its OMPL ParamSet. */
    void applyOmplParameters(ompl::base::Planner &planner, const ParamSet &params);

    /** The planner of a spec, "name" or "name:key=value,...", on the context's problem. A spec with
        parameters names the planner by its whole text; without, OMPL's planners keep OMPL's name
        (BITstar is called kBITstar, its default k-nearest variant) and Junction's the name they were
        asked by. Unknown names, keys and values are RegistryError/ParamError naming what is known. */
    ompl::base::PlannerPtr allocatePlanner(const PlannerRegistry &registry, const std::string &spec,
                                           const PlannerContext &context);

    /** Seeds a SeededPlanner; false for the others. */
    bool seedPlanner(ompl::base::Planner &planner, std::uint64_t seed);
} // namespace junction::planners
