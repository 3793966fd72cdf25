#include "junction/planners/PlannerRegistry.h"

#include "junction/framework/Spec.h"
#include "junction/planners/DrrtStar.h"
#include "junction/planners/PrioritizedPlanner.h"
#include "junction/planners/lattice/DefaultLattices.h"
#include "junction/planners/scenario/PlanningError.h"

#include <cmath>
#include <functional>
#include <map>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Console.h>
#include <sstream>
#include <stdexcept>

namespace junction::planners
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        /** dRRT* as the benchmark runs it, on the scenario's robots. */
        class LatticeDrrtStar : public DrrtStar
        {
        public:
            LatticeDrrtStar(const ob::SpaceInformationPtr &si, const Scenario &scenario, Lattices lattices)
              : DrrtStar(si, std::move(lattices), scenario.robots)
            {
            }

            /** Benchmark runs are independent: each starts with an empty conflict cache (setting
                the resolution drops it). */
            void clear() override
            {
                DrrtStar::clear();
                setMaxStep(getMaxStep());
            }
        };

        /** BIT* and ABIT* of OMPL 1.5.2 without their progress properties "current free states" and
            "current graph vertices": they walk the planner's nearest-neighbour structures from the
            benchmark's progress thread while the planner prunes and rebuilds them, which crashed a
            benchmark (SIGSEGV in NearestNeighborsGNAT::list during ImplicitGraph::prune). */
        template <class P> class WithoutGraphProgress : public P
        {
        public:
            explicit WithoutGraphProgress(const ob::SpaceInformationPtr &si)
              : P(si)
            {
                this->plannerProgressProperties_.erase("current free states INTEGER");
                this->plannerProgressProperties_.erase("current graph vertices INTEGER");
            }
        };

        /** A space information on which planners can be constructed to read their parameters. */
        const ob::SpaceInformationPtr &schemaSpace()
        {
            static const ob::SpaceInformationPtr si = []
            {
                auto space = std::make_shared<ob::SE2StateSpace>();
                ob::RealVectorBounds bounds(2);
                bounds.setLow(0.0);
                bounds.setHigh(1.0);
                space->setBounds(bounds);
                return std::make_shared<ob::SpaceInformation>(space);
            }();
            return si;
        }

        /** OMPL's planner P with the values of its declared parameters. */
        template <class P> class OmplPlannerFactory : public PlannerFactory
        {
        public:
            using PlannerFactory::PlannerFactory;

            static ParamSet parameters()
            {
                // Read once: every create() and listing asks for the schema.
                static const ParamSet params = omplParameters(P(schemaSpace()).params());
                return params;
            }

            ob::PlannerPtr allocate(const PlannerContext &context) const override
            {
                auto planner = std::make_shared<P>(context.problem->spaceInformation());
                applyOmplParameters(*planner, params_);
                return planner;
            }
        };

        template <class P> void addOmpl(PlannerRegistry &registry, const std::string &name, std::string description)
        {
            registry.add<OmplPlannerFactory<P>>(name, std::move(description));
        }

        void declareLattice(ParamSet &p)
        {
            p.declareReal("base", defaultLatticeBase, 0.05, 1000.0, "lattice base b of every robot");
            p.declareReal("height", defaultLatticeHeight, 0.01, 1000.0, "lattice height h of every robot");
        }

        /** Every robot's lattice with the base and height of `p`. */
        Lattices lattices(const CentralizedProblem &problem, const ParamSet &p)
        {
            return buildLattices(problem.scenario(), *problem.map(), p.real("base"), p.real("height"),
                                 problem.settings().maxStep);
        }

        /** A Junction planner P on default lattices: base and height, then P's own OMPL parameters
            (max_step is the problem's, so it is not offered). */
        template <class P> class LatticePlannerFactory : public PlannerFactory
        {
        public:
            using PlannerFactory::PlannerFactory;

            static ParamSet parameters()
            {
                // Read once: every create() and listing asks for the schema.
                static const ParamSet params = []
                {
                    ParamSet p;
                    declareLattice(p);
                    const CentralizedProblem &schema = *schemaProblem();
                    const ParamSet own = omplParameters(make(schema, lattices(schema, p))->params());
                    for (const ParamSpec &spec : own.specs())
                        if (spec.name != "max_step")
                            p.declare(spec);
                    return p;
                }();
                return params;
            }

            ob::PlannerPtr allocate(const PlannerContext &context) const override
            {
                auto planner = make(*context.problem, lattices(*context.problem, params_));
                applyOmplParameters(*planner, params_);
                planner->setName(params_.owner());
                return planner;
            }

        private:
            static const CentralizedProblem *schemaProblem()
            {
                // One robot on an empty map: enough for P to declare its parameters.
                static const CentralizedProblem problem = []
                {
                    Scenario s;
                    s.name = "schema";
                    s.map.width = s.map.height = 10.0;
                    RobotSpec r;
                    r.id = "r";
                    r.start = {2.0, 5.0, 0.0};
                    r.goal = {8.0, 5.0, 0.0};
                    r.reference = {{2.0, 5.0}, {8.0, 5.0}};
                    s.robots = {r};
                    return CentralizedProblem(s);
                }();
                return &problem;
            }

            static std::shared_ptr<P> make(const CentralizedProblem &problem, Lattices lattices)
            {
                auto planner = std::make_shared<P>(problem.spaceInformation(), problem.scenario(), std::move(lattices));
                if constexpr (std::is_same_v<P, LatticeDrrtStar>)
                    planner->setIterations(100000000); // the time limit ends the run
                planner->setMaxStep(problem.settings().maxStep);
                return planner;
            }
        };

        /** Numbers of an OMPL range suggestion "lo:step:hi" (or "lo,hi"). */
        std::vector<double> suggestionNumbers(const std::string &suggestion)
        {
            std::vector<double> out;
            std::string item;
            std::stringstream in(suggestion);
            while (std::getline(in, item, suggestion.find(':') != std::string::npos ? ':' : ','))
            {
                std::size_t used = 0;
                try
                {
                    out.push_back(std::stod(item, &used));
                }
                catch (const std::exception &)
                {
                    return {};
                }
                if (used != item.size())
                    return {};
            }
            return out;
        }

        bool isInteger(const std::string &text)
        {
            if (text.empty())
                return false;
            std::size_t i = text[0] == '-' ? 1 : 0;
            return i < text.size() && text.find_first_not_of("0123456789", i) == std::string::npos;
        }
    } // namespace

    ParamSet omplParameters(const ob::ParamSet &params)
    {
        // Reading a value runs the planner's getter; some warn about deprecated options.
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        struct Restore
        {
            ompl::msg::LogLevel level;
            ~Restore()
            {
                ompl::msg::setLogLevel(level);
            }
        } restore{level};
        ParamSet out;
        std::vector<std::string> names;
        params.getParamNames(names);
        for (const std::string &name : names)
        {
            const ob::GenericParamPtr &param = params.getParams().at(name);
            const std::string value = param->getValue();
            const std::string suggestion = param->getRangeSuggestion();
            const std::string help = "OMPL parameter" + (suggestion.empty() ? "" : " (suggested " + suggestion + ")");
            const std::vector<double> numbers = suggestionNumbers(suggestion);
            if (suggestion == "0,1")
                out.declareBoolean(name, value == "1", help);
            else if (numbers.empty() && suggestion.find(',') != std::string::npos)
            {
                std::vector<std::string> choices;
                std::string item;
                std::stringstream in(suggestion);
                while (std::getline(in, item, ','))
                    choices.push_back(item);
                out.declareChoice(name, value, choices, help);
            }
            else
            {
                double lo = -1e12, hi = 1e12;
                if (numbers.size() >= 2)
                {
                    lo = numbers.front();
                    hi = numbers.back();
                }
                const bool integer = isInteger(value) && suggestion.find('.') == std::string::npos;
                double v = 0.0;
                try
                {
                    v = std::stod(value);
                }
                catch (const std::exception &)
                {
                    continue; // not a number: not offered
                }
                if (!std::isfinite(v))
                    continue;         // e.g. cost_threshold=inf: ParamSet holds finite numbers only, OMPL keeps its own
                lo = std::min(lo, v); // a default outside its own suggestion stays allowed
                hi = std::max(hi, v);
                if (integer)
                    out.declareInteger(name, std::llround(v), std::llround(std::ceil(lo)), std::llround(std::floor(hi)),
                                       help);
                else
                    out.declareReal(name, v, lo, hi, help);
            }
        }
        return out;
    }

    void applyOmplParameters(ob::Planner &planner, const ParamSet &params)
    {
        ob::ParamSet &own = planner.params();
        for (const ParamSpec &spec : params.specs())
        {
            if (!own.hasParam(spec.name))
                continue;
            const std::string current = own[spec.name].getValue();
            std::string value = params.text(spec.name);
            if (spec.type == ParamType::Boolean)
                value = params.boolean(spec.name) ? "1" : "0";
            else if (spec.type == ParamType::Real || spec.type == ParamType::Integer)
            {
                if (std::stod(current) == params.real(spec.name))
                    continue; // unchanged: OMPL keeps its own value and formatting
            }
            if (value == current)
                continue;
            if (!own.setParam(spec.name, value))
                throw ParamError(params.owner() + ": OMPL refused " + spec.name + "=" + value);
        }
    }

    void registerOmplPlanners(PlannerRegistry &r)
    {
        addOmpl<og::RRTConnect>(r, "RRTConnect", "bidirectional RRT (Kuffner, LaValle 2000)");
        addOmpl<og::RRT>(r, "RRT", "rapidly-exploring random tree (LaValle 1998)");
        addOmpl<og::RRTstar>(r, "RRTstar", "asymptotically optimal RRT (Karaman, Frazzoli 2011)");
        addOmpl<og::InformedRRTstar>(r, "InformedRRTstar", "RRT* with informed sampling (Gammell et al. 2014)");
        addOmpl<og::SORRTstar>(r, "SORRTstar", "sorted informed RRT* (Gammell et al. 2018)");
        addOmpl<og::RRTsharp>(r, "RRTsharp", "RRT# (Arslan, Tsiotras 2013)");
        addOmpl<og::RRTXstatic>(r, "RRTXstatic", "RRTX for static environments (Otte, Frazzoli 2016)");
        addOmpl<og::LazyRRT>(r, "LazyRRT", "RRT with lazy collision checking");
        addOmpl<og::TRRT>(r, "TRRT", "transition-based RRT (Jaillet et al. 2010)");
        addOmpl<og::BiTRRT>(r, "BiTRRT", "bidirectional T-RRT (Devaurs et al. 2013)");
        addOmpl<og::LBTRRT>(r, "LBTRRT", "lower-bound tree RRT (Salzman, Halperin 2014)");
        addOmpl<og::LazyLBTRRT>(r, "LazyLBTRRT", "lazy LBT-RRT");
        addOmpl<WithoutGraphProgress<og::BITstar>>(r, "BITstar", "batch informed trees (Gammell et al. 2015)");
        addOmpl<WithoutGraphProgress<og::ABITstar>>(r, "ABITstar", "advanced BIT* (Strub, Gammell 2020)");
        addOmpl<og::AITstar>(r, "AITstar", "adaptively informed trees (Strub, Gammell 2020)");
        addOmpl<og::PRM>(r, "PRM", "probabilistic roadmap (Kavraki et al. 1996)");
        addOmpl<og::PRMstar>(r, "PRMstar", "asymptotically optimal PRM (Karaman, Frazzoli 2011)");
        addOmpl<og::LazyPRM>(r, "LazyPRM", "PRM with lazy collision checking (Bohlin, Kavraki 2000)");
        addOmpl<og::LazyPRMstar>(r, "LazyPRMstar", "asymptotically optimal lazy PRM");
        addOmpl<og::SPARS>(r, "SPARS", "sparse roadmap spanner (Dobson, Bekris 2012)");
        addOmpl<og::SPARStwo>(r, "SPARStwo", "SPARS2 (Dobson, Bekris 2013)");
        addOmpl<og::FMT>(r, "FMT", "fast marching tree (Janson et al. 2015)");
        addOmpl<og::BFMT>(r, "BFMT", "bidirectional FMT* (Starek et al. 2015)");
        addOmpl<og::EST>(r, "EST", "expansive space trees (Hsu et al. 1997)");
        addOmpl<og::BiEST>(r, "BiEST", "bidirectional EST");
        addOmpl<og::ProjEST>(r, "ProjEST", "EST on a projection (robots' xy)");
        addOmpl<og::KPIECE1>(r, "KPIECE1", "KPIECE on a projection (Sucan, Kavraki 2009)");
        addOmpl<og::BKPIECE1>(r, "BKPIECE1", "bidirectional KPIECE");
        addOmpl<og::LBKPIECE1>(r, "LBKPIECE1", "lazy bidirectional KPIECE");
        addOmpl<og::SBL>(r, "SBL", "single-query bidirectional lazy planner (Sanchez, Latombe 2003)");
        addOmpl<og::STRIDE>(r, "STRIDE", "search tree with resolution-independent density estimation");
        addOmpl<og::PDST>(r, "PDST", "path-directed subdivision tree (Ladd, Kavraki 2004)");
        addOmpl<og::SST>(r, "SST", "stable sparse RRT (Li, Littlefield, Bekris 2016)");
    }

    void registerLatticePlanners(PlannerRegistry &r)
    {
        r.add<LatticePlannerFactory<LatticeDrrtStar>>(
            "dRRT*", "[junction] dRRT* on the tensor product of default lattice roadmaps (base, height)");
        r.add<LatticePlannerFactory<PrioritizedPlanner>>(
            "PP", "[junction] prioritized planning on default lattices with waiting (order=scenario|longest, "
                  "final_runs=as_planned|full_speed)");
        r.add<LatticePlannerFactory<PrioritizedPlanner>>("prioritized", "[junction] the same as PP");
    }

    void registerBuiltinPlanners(PlannerRegistry &registry)
    {
        registerOmplPlanners(registry);
        registerLatticePlanners(registry);
    }

    ob::PlannerPtr allocatePlanner(const PlannerRegistry &registry, const std::string &text,
                                   const PlannerContext &context)
    {
        if (context.problem == nullptr)
            throw PlanningError("allocatePlanner: no problem");
        const Spec spec = parseSpec(text);
        const std::shared_ptr<PlannerFactory> factory = registry.create(spec);
        ob::PlannerPtr planner = factory->allocate(context);
        if (!spec.params.empty())
            planner->setName(text);
        return planner;
    }

    bool seedPlanner(ob::Planner &planner, std::uint64_t seed)
    {
        if (auto *seeded = dynamic_cast<SeededPlanner *>(&planner))
        {
            seeded->setSeed(seed);
            return true;
        }
        return false;
    }
} // namespace junction::planners
