#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include "junction/framework/Rng.h"
#include "junction/framework/Spec.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/planners/scenario/FinalRuns.h"
#include "junction/planners/scenario/PlanningError.h"
#include "junction/planners/scenario/Retiming.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <ompl/base/PlannerTerminationCondition.h>
#include <stdexcept>

namespace junction::problems
{
    using namespace planners;
    namespace ob = ompl::base;

    namespace
    {
        std::vector<Vec2> referenceOf(const RobotSpec &robot)
        {
            if (!robot.reference.empty())
                return robot.reference;
            return {{robot.start.x, robot.start.y}, {robot.goal.x, robot.goal.y}};
        }
    } // namespace

    LatticePipelineSettings LatticePipelineSettings::fromParams(const ParamSet &params)
    {
        LatticePipelineSettings s;
        s.iterations = static_cast<unsigned int>(params.integer("iterations"));
        s.goalBias = params.real("goal_bias");
        s.fastWaiting = params.boolean("fast_waiting");
        s.maxStep = params.real("max_step");
        s.objective = Objective::parse(params.choice("objective"), params.real("w"));
        s.seed = params.choice("seed");
        return s;
    }

    LatticePipeline::LatticePipeline(Scenario scenario, LatticePipelineSettings settings)
      : settings_(settings)
    {
        if (scenario.robots.empty())
            throw PlanningError("lattice planner: scenario " + scenario.name + " has no robots");
        for (const RobotSpec &robot : scenario.robots)
        {
            references_.emplace_back(referenceOf(robot));
            freeFlow_ += references_.back().length() / robot.maxSpeed;
        }
        CentralizedSettings problem;
        problem.maxStep = settings_.maxStep;
        problem_ = std::make_unique<CentralizedProblem>(std::move(scenario), problem);
    }

    LatticePipeline::~LatticePipeline() = default;

    LatticePlan LatticePipeline::plan(std::span<const double> x, std::uint64_t seed) const
    {
        using Clock = std::chrono::steady_clock;
        const auto started = Clock::now();
        auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
        const Scenario &scenario = problem_->scenario();
        const ObstacleMap &map = *problem_->map();
        const std::size_t n = scenario.robots.size();
        if (x.size() != 2 * n)
            throw PlanningError("lattice planner: x has " + std::to_string(x.size()) + " values, " +
                                std::to_string(2 * n) + " expected (b_i, h_i per robot)");
        LatticePlan out;
        for (std::size_t i = 0; i < n; ++i)
        {
            out.roadmaps.push_back(std::make_shared<const LatticeRoadmap>(scenario.robots[i], references_[i], x[2 * i],
                                                                          x[2 * i + 1], map, settings_.maxStep));
            const LatticeRoadmap &r = *out.roadmaps.back();
            out.connected = out.connected && r.costToGo()[r.start()] < LatticeRoadmap::unreachable;
        }
        out.latticeSeconds = since(started);
        auto finish = [&]
        {
            out.seconds = since(started);
            return std::move(out);
        };
        if (!out.connected)
            return finish();

        const auto searchStarted = Clock::now();
        // A lattice starts and ends at its robot's start and goal poses, the problem's.
        DrrtStar planner(problem_->spaceInformation(), out.roadmaps, scenario.robots);
        planner.setIterations(settings_.iterations);
        planner.setGoalBias(settings_.goalBias);
        planner.setFastWaiting(settings_.fastWaiting);
        planner.setMaxStep(settings_.maxStep);
        planner.setObjective(settings_.objective.name());
        planner.setWeight(settings_.objective.weight);
        planner.setSeedPlanner(settings_.seed);
        planner.setSeed(seed);
        planner.setRecordsPath(false); // the pipeline reads the vertices and the executed plan
        planner.setProblemDefinition(problem_->newProblemDefinition());
        planner.setup();
        const ob::PlannerStatus status = planner.solve(ob::plannerNonTerminatingCondition());
        out.iterations = planner.iterationsDone();
        out.firstSolutionIteration = planner.firstSolutionIteration();
        out.treeSize = planner.treeSize();
        out.freeFlow = freeFlow_;
        // dRRT* minimizes the flowtime for delay: its bound less the free-flow times.
        out.lowerBound = planner.lowerBound() - (settings_.objective.kind == ObjectiveKind::Delay ? out.freeFlow : 0.0);
        out.progress = planner.progress();
        out.seed = planner.seedOutcome();
        out.conflicts = planner.conflictStats();
        out.searchSeconds = since(searchStarted);
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
            return finish();

        for (const CompositeVertex &v : planner.solutionVertices())
        {
            std::vector<Pose> poses(n);
            for (std::size_t i = 0; i < n; ++i)
                poses[i] = out.roadmaps[i]->vertex(v[i]).pose;
            out.steps.push_back(std::move(poses));
        }
        const auto validationStarted = Clock::now();
        if (!planner.executedTrajectories().empty())
        {
            // Executed retimed, or the seed planner's own plan; should the validator ever reject
            // that, the synchronized steps stand (when there are any).
            out.trajectories = planner.executedTrajectories();
            out.validation = validateTrajectories(scenario, out.trajectories);
            if (out.validation.valid)
            {
                out.seedPlanWon = planner.bestIsSeedPlan();
                out.retimed = !out.seedPlanWon;
                out.steps = compositePoses(out.trajectories);
            }
            else if (!out.steps.empty())
                out.trajectories.clear();
        }
        if (out.trajectories.empty())
        {
            out.trajectories = buildTrajectories(scenario.robots, out.steps);
            out.validation = validateTrajectories(scenario, out.trajectories);
        }
        out.validationSeconds = since(validationStarted);
        out.solved = out.validation.valid;
        if (settings_.objective.timed())
            out.cost = settings_.objective.value(out.validation, out.freeFlow);
        else
            for (const RobotTrajectory &t : out.trajectories)
                out.cost += t.pathLength();
        return finish();
    }

    std::size_t LatticePipeline::tightenFinalRuns(LatticePlan &plan) const
    {
        if (!settings_.objective.timed() || !plan.solved)
            return 0;
        const std::size_t sped = planners::tightenFinalRuns(problem_->scenario(), settings_.objective, plan.freeFlow,
                                                            plan.trajectories, plan.validation);
        if (sped > 0)
        {
            plan.steps = compositePoses(plan.trajectories);
            plan.cost = settings_.objective.value(plan.validation, plan.freeFlow);
        }
        plan.finalRunsTightened += sped;
        return sped;
    }

    ParamSet LatticeRoadmapProblem::parameters()
    {
        ParamSet p;
        std::vector<std::string> names = builtinScenarioNames();
        if (names.empty())
            names.push_back("paper-1"); // resolveScenario then reports where it looked
        const std::string def = std::find(names.begin(), names.end(), "paper-1") != names.end() ? "paper-1" : names[0];
        p.declareNameOrPath("scenario", def, names,
                            "scenario file (.yaml, .json) or a name from `junction list scenarios`");
        const ParamSet knobs = DrrtStar::parameters();
        for (ParamSpec spec : knobs.specs())
        {
            if (spec.name == "iterations")
            {
                spec.defaultValue = std::to_string(LatticePipelineSettings{}.iterations);
                spec.help = "dRRT* iteration budget of one evaluation";
            }
            p.declare(std::move(spec));
        }
        p.declareReal("b_min", 1.0, 0.05, 1000.0, "lower bound of every lattice base b_i");
        p.declareReal("b_max", 6.0, 0.05, 1000.0, "upper bound of every lattice base b_i");
        p.declareReal("h_min", 0.5, 0.01, 1000.0, "lower bound of every lattice height h_i");
        p.declareReal("h_max", 5.0, 0.01, 1000.0, "upper bound of every lattice height h_i");
        return p;
    }

    LatticeRoadmapProblem::LatticeRoadmapProblem(const ParamSet &params)
      : LatticeRoadmapProblem(resolveScenario(params.choice("scenario"), referencePlanner()), params)
    {
    }

    LatticeRoadmapProblem::LatticeRoadmapProblem(Scenario scenario, const ParamSet &params)
    {
        const double bMin = params.real("b_min"), bMax = params.real("b_max");
        const double hMin = params.real("h_min"), hMax = params.real("h_max");
        const std::string owner = params.owner().empty() ? "lattice" : params.owner();
        if (!(bMin < bMax))
            throw ParamError(owner + ": b_min must be below b_max");
        if (!(hMin < hMax))
            throw ParamError(owner + ": h_min must be below h_max");
        const LatticePipelineSettings settings = LatticePipelineSettings::fromParams(params);
        ParamValues values = params.values();
        // The value given when it names this scenario (a file path stays re-creatable), else its name.
        for (auto &[key, value] : values)
            if (key == "scenario" && value != scenario.source)
                value = scenario.name;
        name_ = toString(Spec{owner, values}); // quotes a path that holds ',' or ':'

        planner_ = std::make_unique<LatticePipeline>(std::move(scenario), settings);

        const std::size_t n = planner_->scenario().robots.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            bounds_.lower.insert(bounds_.lower.end(), {bMin, hMin});
            bounds_.upper.insert(bounds_.upper.end(), {bMax, hMax});
        }
        // A path in G_i has at most 2(R-1) edges (each raises the station) and each edge is at most
        // its arc advance plus 2h long; q^1 and q^R may sit off the polyline's ends. That bounds
        // each robot's path length U_i; a synchronized step lasts at most the sum of its robots'
        // len_i / v_i, so every makespan is below sum_i U_i / v_i (retiming only shortens it), every
        // flowtime below N times that (docs/planning.md, "Penalty").
        double timeBound = 0.0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const RobotSpec &r = planner_->scenario().robots[i];
            const ReferencePath &path = planner_->references()[i];
            const Vec2 a = path.point(0.0), b = path.point(path.length());
            const double ends =
                std::hypot(a.x - r.start.x, a.y - r.start.y) + std::hypot(b.x - r.goal.x, b.y - r.goal.y);
            const double bound = path.length() + 2.0 * ends + 4.0 * hMax * std::ceil(path.length() / bMin);
            penaltyBase_ += bound;
            timeBound += bound / r.maxSpeed;
            referenceTotal_ += path.length();
        }
        const double robots = static_cast<double>(n);
        switch (settings.objective.kind)
        {
        case ObjectiveKind::Length:
            break;
        case ObjectiveKind::Makespan:
            penaltyBase_ = timeBound;
            break;
        case ObjectiveKind::Flowtime:
        case ObjectiveKind::Delay:
            penaltyBase_ = robots * timeBound;
            break;
        case ObjectiveKind::Weighted:
            penaltyBase_ += settings.objective.weight * robots * timeBound;
            break;
        }
        penaltyBase_ = std::ceil(penaltyBase_ + 1.0);
    }

    std::uint64_t LatticeRoadmapProblem::plannerSeed(std::span<const double> x) const
    {
        std::uint64_t seed = deriveSeed(runSeed_, {hashName("lattice-drrt")});
        for (double v : x)
            seed = deriveSeed(seed, {std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v)});
        return seed;
    }

    LatticePlan LatticeRoadmapProblem::plan(std::span<const double> x) const
    {
        return planner_->plan(x, plannerSeed(x));
    }

    Evaluation LatticeRoadmapProblem::grade(const LatticePlan &plan) const
    {
        Evaluation e;
        e.feasible = plan.solved;
        std::size_t waits = 0, vertices = 0, edges = 0;
        for (const RobotTrajectory &t : plan.trajectories)
            waits += waitCount(t);
        for (const auto &r : plan.roadmaps)
        {
            vertices += r->numVertices();
            edges += r->numEdges();
        }
        if (plan.solved)
            e.cost = plan.cost;
        else if (!plan.connected)
        {
            // Worst level: some lattice cannot reach its goal; graded by those robots' path lengths.
            e.cost = penaltyBase_ + referenceTotal_;
            for (const auto &r : plan.roadmaps)
                if (!(r->costToGo()[r->start()] < LatticeRoadmap::unreachable))
                    e.cost += r->pathLength();
        }
        else if (!plan.trajectories.empty())
            e.cost = penaltyBase_ + referenceTotal_; // the validator rejected the planner's path
        else
            e.cost = penaltyBase_ + std::min(plan.progress.remainingArc, referenceTotal_);
        e.metrics = {
            {"feasible", plan.solved ? 1.0 : 0.0},
            {"connected", plan.connected ? 1.0 : 0.0},
            {"validator_rejected", !plan.solved && !plan.trajectories.empty() ? 1.0 : 0.0},
            {"sum_length", plan.solved ? plan.validation.totalLength : 0.0},
            {"makespan", plan.solved ? plan.validation.makespan : 0.0},
            {"flowtime", plan.solved ? plan.validation.flowtime : 0.0},
            {"delay", plan.solved ? plan.validation.delay : 0.0},
            {"retimed", plan.retimed ? 1.0 : 0.0},
            {"waits", static_cast<double>(waits)},
            {"min_clearance", plan.solved ? plan.validation.minClearance : 0.0},
            {"iterations", static_cast<double>(plan.iterations)},
            {"first_solution_iteration", static_cast<double>(plan.firstSolutionIteration)},
            {"tree_size", static_cast<double>(plan.treeSize)},
            {"lower_bound", plan.lowerBound},
            {"robots_at_goal", static_cast<double>(plan.solved ? plan.roadmaps.size() : plan.progress.robotsAtGoal)},
            {"remaining_arc", plan.solved ? 0.0 : plan.progress.remainingArc},
            {"lattice_vertices", static_cast<double>(vertices)},
            {"lattice_edges", static_cast<double>(edges)},
            {"narrow_checks", static_cast<double>(plan.conflicts.narrowChecks)},
            {"time", plan.seconds}};
        if (plan.seed.ran) // seed=pp only, so that the default records keep their fields
            e.metrics.insert({{"seed_solved", plan.seed.solved ? 1.0 : 0.0},
                              {"seed_converted", plan.seed.converted ? 1.0 : 0.0},
                              {"seed_cost", plan.seed.solved ? plan.seed.cost : 0.0},
                              {"seed_plan_kept", plan.seedPlanWon ? 1.0 : 0.0},
                              {"seed_time", plan.seed.seconds}});
        return e;
    }

    Evaluation LatticeRoadmapProblem::evaluate(std::span<const double> x) const
    {
        return grade(plan(x));
    }

    void registerPlanningProblems(Registry<Problem> &registry)
    {
        registry.add<LatticeRoadmapProblem>(
            "lattice",
            "Parque's lattice-roadmap planning cost: x = (b_1, h_1, ..., b_N, h_N), f = sum of path lengths "
            "(or objective=makespan|flowtime|delay|weighted) found by dRRT*, a graded penalty when infeasible");
    }
} // namespace junction::problems
