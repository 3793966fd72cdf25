// The Python module `junction` (docs/python.md): registries, scenarios, the solve use case, studies,
// and optimizers and problems written in Python, all through the same C++ objects the CLI uses.
// Long C++ work runs without the GIL; calls back into Python take it again (PythonComponents.h).

#include "PythonComponents.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/Plugin.h"
#include "junction/framework/Spec.h"
#include "junction/framework/study/JsonLines.h"
#include "junction/framework/study/Statistics.h"
#include "junction/framework/study/StudyRunner.h"
#include "junction/optimizers/Builtins.h"
#include "junction/planners/PlannerRegistry.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/planners/lattice/LatticePicture.h"
#include "junction/planners/scenario/ScenarioJson.h"
#include "junction/planners/scenario/Viewer.h"
#include "junction/problems/Builtins.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"
#include "junction/problems/lattice/OptimizerPlanner.h"
#include "junction/problems/lattice/Solve.h"

#include <optional>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace py = pybind11;
using namespace junction;

namespace
{
    /** The module's registries, filled as the CLI's (cli/Context.cpp). Never destroyed: entries may
        hold Python classes, which must not be freed after the interpreter is gone. */
    struct ModuleContext
    {
        Registry<Optimizer> optimizers{"optimizer"};
        Registry<Problem> problems{"problem"};
        planners::PlannerRegistry planners{"planner"};

        ModuleContext()
        {
            registerBuiltinOptimizers(optimizers);
            registerBuiltinProblems(problems);
            problems::registerPlanningProblems(problems);
            planners::registerBuiltinPlanners(planners);
            problems::registerOptimizerPlanners(planners, optimizers);
        }
    };

    ModuleContext &context()
    {
        static ModuleContext *c = new ModuleContext();
        return *c;
    }

    template <class T> std::vector<std::string> names(const Registry<T> &registry)
    {
        std::vector<std::string> out;
        for (const auto *entry : registry.entries())
            out.push_back(entry->name);
        return out;
    }

    const char *typeName(ParamType type)
    {
        switch (type)
        {
        case ParamType::Real:
            return "real";
        case ParamType::Integer:
            return "integer";
        case ParamType::Boolean:
            return "boolean";
        default:
            return "choice";
        }
    }

    py::dict describe(const ParamSet &params)
    {
        py::dict out;
        for (const ParamSpec &spec : params.specs())
            out[spec.name.c_str()] =
                py::dict(py::arg("type") = typeName(spec.type), py::arg("default") = spec.defaultValue,
                         py::arg("value") = params.text(spec.name), py::arg("allowed") = spec.allowed(),
                         py::arg("help") = spec.help);
        return out;
    }

    template <class Json> py::object fromJson(const Json &json)
    {
        return py::module_::import("json").attr("loads")(json.dump());
    }

    planners::Scenario scenarioOf(const py::object &scenario)
    {
        if (py::isinstance<planners::Scenario>(scenario))
            return scenario.cast<planners::Scenario>();
        const std::string name = py::str(scenario);
        py::gil_scoped_release release;
        return planners::resolveScenario(name, planners::referencePlanner());
    }

    /** The lattice problem of a scenario with further parameters ("iterations=4000"), as `solve --problem`. */
    ParamSet latticeParams(const std::string &problem)
    {
        ParamSet params = context().problems.parameters("lattice");
        if (!problem.empty())
            params.setAll(parseSpec("lattice:" + problem).params);
        return params;
    }

    /** A stop request that notices Ctrl-C: the search ends as a spent budget would. */
    bool interrupted()
    {
        py::gil_scoped_acquire gil;
        return PyErr_CheckSignals() != 0;
    }

    struct PySolveResult
    {
        problems::SolveResult solved;
        std::string optimizer;
        std::string label;
    };

    struct PyOptimization
    {
        OptimizationResult result;
        std::vector<double> trace;
        double seconds = 0.0;
    };

    PyOptimization minimize(const Optimizer &optimizer, Problem &problem, std::size_t fes, std::uint64_t seed)
    {
        py::gil_scoped_release release;
        problem.setRunSeed(seed);
        ObservedProblem observed(problem, fes);
        Rng rng(seed);
        PyOptimization out;
        out.result = optimizer.minimize(observed, rng);
        out.trace = observed.trace();
        out.seconds = observed.elapsedSeconds();
        return out;
    }

    PySolveResult solve(const py::object &scenarioArg, const std::string &optimizerSpec, std::size_t fes,
                        std::uint64_t seed, const std::string &problemSpec)
    {
        const planners::Scenario scenario = scenarioOf(scenarioArg);
        problems::LatticeRoadmapProblem problem(scenario, latticeParams(problemSpec));
        const auto optimizer = context().optimizers.create(optimizerSpec);
        problems::SolveSettings settings;
        settings.budget = fes;
        settings.seed = seed;
        settings.stop = interrupted;
        settings.extra = {{"optimizer", {{"name", optimizer->name()}, {"params", optimizer->params().toString()}}}};
        PySolveResult out;
        {
            py::gil_scoped_release release;
            out.solved = problems::solve(problem, *optimizer, settings);
        }
        if (PyErr_Occurred())
            throw py::error_already_set(); // KeyboardInterrupt
        out.optimizer = optimizer->name();
        out.label = scenario.name + ": " + optimizer->name() + ", seed " + std::to_string(seed);
        return out;
    }

    std::vector<std::string> suiteOf(const std::string &suite)
    {
        std::vector<std::string> specs;
        for (const auto &name : planners::builtinScenarioNames())
            if (name.rfind(suite + "-", 0) == 0)
                specs.push_back("lattice:scenario=" + name);
        if (specs.empty())
            throw StudyError("unknown suite '" + suite + "'");
        return specs;
    }
} // namespace

PYBIND11_MODULE(junction, m)
{
    m.doc() = "Junction: multi-robot coordinated planning at intersections (docs/python.md)";
    // Raised by ObservedProblem.evaluate once the budget is spent; a Python optimizer lets it propagate.
    python::setBudgetExhaustedType(py::register_exception<BudgetExhausted>(m, "BudgetExhausted", PyExc_RuntimeError));

    py::class_<Rng>(m, "Rng", "The run's random stream (MT19937-64); draw only from it for reproducible runs")
        .def(py::init<std::uint64_t>(), py::arg("seed"))
        .def_property_readonly("seed", &Rng::seed)
        .def("uniform", py::overload_cast<>(&Rng::uniform), "uniform in [0, 1)")
        .def("uniform", py::overload_cast<double, double>(&Rng::uniform), py::arg("lo"), py::arg("hi"))
        .def("normal", &Rng::normal, py::arg("mean") = 0.0, py::arg("sd") = 1.0)
        .def("cauchy", &Rng::cauchy, py::arg("location"), py::arg("scale"))
        .def("index", &Rng::index, py::arg("n"), "uniform integer in [0, n)");

    py::class_<Evaluation>(m, "Evaluation")
        .def_readonly("cost", &Evaluation::cost)
        .def_readonly("feasible", &Evaluation::feasible)
        .def_readonly("metrics", &Evaluation::metrics)
        .def("__repr__",
             [](const Evaluation &e) {
                 return "Evaluation(cost=" + std::to_string(e.cost) + ", feasible=" + (e.feasible ? "True" : "False") +
                        ")";
             });

    py::class_<ObservedProblem>(m, "ObservedProblem",
                                "What an optimizer's search sees: bounds, the budget, evaluate(x) -> cost")
        .def_property_readonly("dimension", &ObservedProblem::dimension)
        .def_property_readonly("lower", [](const ObservedProblem &p) { return p.bounds().lower; })
        .def_property_readonly("upper", [](const ObservedProblem &p) { return p.bounds().upper; })
        .def_property_readonly("budget", &ObservedProblem::budget)
        .def_property_readonly("evaluations", &ObservedProblem::evaluations)
        .def_property_readonly("remaining", &ObservedProblem::remaining)
        .def_property_readonly("best_cost", &ObservedProblem::bestCost)
        .def_property_readonly("best_x", &ObservedProblem::bestX)
        .def(
            "evaluate",
            [](ObservedProblem &p, const std::vector<double> &x)
            {
                py::gil_scoped_release release;
                return p.evaluate(x);
            },
            py::arg("x"), "the cost of x; raises BudgetExhausted once the budget is spent");

    py::class_<Problem, std::shared_ptr<Problem>>(m, "Problem")
        .def_property_readonly("name", &Problem::name)
        .def_property_readonly("dimension", &Problem::dimension)
        .def_property_readonly("lower", [](const Problem &p) { return p.bounds().lower; })
        .def_property_readonly("upper", [](const Problem &p) { return p.bounds().upper; })
        .def("set_run_seed", &Problem::setRunSeed, py::arg("seed"))
        .def(
            "evaluate",
            [](const Problem &p, const std::vector<double> &x)
            {
                if (!p.bounds().contains(x))
                    throw std::invalid_argument(p.name() + ": x is outside the bounds or of the wrong size");
                py::gil_scoped_release release;
                return p.evaluate(x);
            },
            py::arg("x"));

    py::class_<OptimizationResult>(m, "OptimizationResult")
        .def_readonly("x", &OptimizationResult::x)
        .def_readonly("cost", &OptimizationResult::cost)
        .def_readonly("feasible", &OptimizationResult::feasible)
        .def_readonly("evaluations", &OptimizationResult::evaluations);
    py::class_<PyOptimization>(m, "Optimization")
        .def_property_readonly("x", [](const PyOptimization &o) { return o.result.x; })
        .def_property_readonly("cost", [](const PyOptimization &o) { return o.result.cost; })
        .def_property_readonly("feasible", [](const PyOptimization &o) { return o.result.feasible; })
        .def_property_readonly("evaluations", [](const PyOptimization &o) { return o.result.evaluations; })
        .def_readonly("trace", &PyOptimization::trace)
        .def_readonly("seconds", &PyOptimization::seconds);

    py::class_<Optimizer, std::shared_ptr<Optimizer>>(m, "Optimizer")
        .def_property_readonly("name", &Optimizer::name)
        .def_property_readonly("params", [](const Optimizer &o) { return python::parameterDict(o.params()); })
        .def_property_readonly("is_stochastic", &Optimizer::isStochastic)
        .def("minimize", &minimize, py::arg("problem"), py::arg("fes"), py::arg("seed") = 1,
             "runs the optimizer on the problem with a budget of fes evaluations");

    py::class_<planners::PlannerFactory, std::shared_ptr<planners::PlannerFactory>>(m, "Planner")
        .def_property_readonly("name", [](const planners::PlannerFactory &f) { return f.params().owner(); })
        .def_property_readonly("params",
                               [](const planners::PlannerFactory &f) { return python::parameterDict(f.params()); });

    py::class_<planners::Scenario>(m, "Scenario")
        .def_readonly("name", &planners::Scenario::name)
        .def_readonly("description", &planners::Scenario::description)
        .def_property_readonly("size",
                               [](const planners::Scenario &s) {
                                   return std::vector<double>{s.map.width, s.map.height};
                               })
        .def_property_readonly("robots",
                               [](const planners::Scenario &s)
                               {
                                   std::vector<std::string> ids;
                                   for (const auto &r : s.robots)
                                       ids.push_back(r.id);
                                   return ids;
                               })
        .def_property_readonly("obstacles",
                               [](const planners::Scenario &s)
                               {
                                   std::vector<std::vector<std::pair<double, double>>> out;
                                   for (const auto &p : s.map.obstacles)
                                   {
                                       out.emplace_back();
                                       for (const auto &v : p)
                                           out.back().emplace_back(v.x, v.y);
                                   }
                                   return out;
                               })
        .def("to_json", [](const planners::Scenario &s) { return fromJson(planners::scenarioToJson(s)); })
        .def("__repr__", [](const planners::Scenario &s)
             { return "Scenario('" + s.name + "', " + std::to_string(s.robots.size()) + " robots)"; });

    py::class_<PySolveResult>(m, "SolveResult", "A validated plan (solve) and the search behind it")
        .def_property_readonly("feasible", [](const PySolveResult &r) { return r.solved.feasible; })
        .def_property_readonly("cost", [](const PySolveResult &r) { return r.solved.optimization.cost; })
        .def_property_readonly("x", [](const PySolveResult &r) { return r.solved.optimization.x; })
        .def_property_readonly("evaluations", [](const PySolveResult &r) { return r.solved.optimization.evaluations; })
        .def_property_readonly("seconds", [](const PySolveResult &r) { return r.solved.seconds; })
        .def_property_readonly("trace", [](const PySolveResult &r) { return r.solved.trace; })
        .def_property_readonly("metrics", [](const PySolveResult &r) { return r.solved.metrics; })
        .def_property_readonly("optimizer", [](const PySolveResult &r) { return r.optimizer; })
        .def_property_readonly("makespan", [](const PySolveResult &r) { return r.solved.check.makespan; })
        .def_property_readonly("min_clearance", [](const PySolveResult &r) { return r.solved.check.minClearance; })
        .def_property_readonly("min_map_clearance",
                               [](const PySolveResult &r) { return r.solved.check.minMapClearance; })
        .def_property_readonly("measures",
                               [](const PySolveResult &r) {
                                   return r.solved.feasible ? fromJson(planners::viewerMeasures(r.solved.solution))
                                                            : py::object(py::dict());
                               })
        .def_property_readonly("robot_ids",
                               [](const PySolveResult &r)
                               {
                                   std::vector<std::string> ids;
                                   for (const auto &t : r.solved.solution.robots)
                                       ids.push_back(t.id);
                                   return ids;
                               })
        .def_property_readonly(
            "trajectories",
            [](const PySolveResult &r)
            {
                py::dict out; // id -> (n, 4) array of waypoints t, x, y, theta
                for (const auto &t : r.solved.solution.robots)
                {
                    py::array_t<double> a({py::ssize_t(t.waypoints.size()), py::ssize_t(4)});
                    auto v = a.mutable_unchecked<2>();
                    for (py::ssize_t k = 0; k < py::ssize_t(t.waypoints.size()); ++k)
                    {
                        const auto &w = t.waypoints[std::size_t(k)];
                        v(k, 0) = w.t, v(k, 1) = w.pose.x, v(k, 2) = w.pose.y, v(k, 3) = w.pose.theta;
                    }
                    out[t.id.c_str()] = a;
                }
                return out;
            },
            "robot id -> numpy array (n, 4) of waypoints [t, x, y, theta]")
        .def(
            "pose_at",
            [](const PySolveResult &r, const std::string &id, double t)
            {
                for (const auto &trajectory : r.solved.solution.robots)
                    if (trajectory.id == id)
                    {
                        const planners::Pose p = trajectory.poseAt(t);
                        return std::vector<double>{p.x, p.y, p.theta};
                    }
                throw py::key_error("no robot '" + id + "'");
            },
            py::arg("robot"), py::arg("t"))
        .def_property_readonly("solution_json", [](const PySolveResult &r) { return r.solved.solutionText; })
        .def_property_readonly("scenario", [](const PySolveResult &r) { return r.solved.solution.scenario; })
        .def(
            "write_viewer",
            [](const PySolveResult &r, const std::string &path)
            {
                if (!r.solved.feasible)
                    throw std::runtime_error("no feasible plan to show");
                std::vector<const planners::LatticeRoadmap *> roadmaps;
                for (const auto &g : r.solved.plan.roadmaps)
                    roadmaps.push_back(g.get());
                writeFileAtomically(
                    path, planners::viewerPage({{r.label, r.solved.solution, planners::latticeEdges(roadmaps)}},
                                               "Junction: " + r.solved.solution.scenario.name));
            },
            py::arg("path"), "writes the animated viewer page (docs/viewer.md)")
        .def(
            "write_solution",
            [](const PySolveResult &r, const std::string &path) { writeFileAtomically(path, r.solved.solutionText); },
            py::arg("path"))
        .def("__repr__", [](const PySolveResult &r)
             { return "SolveResult(" + r.label + ", cost=" + std::to_string(r.solved.optimization.cost) + ")"; });

    m.def("list_optimizers", [] { return names(context().optimizers); });
    m.def("list_problems", [] { return names(context().problems); });
    m.def("list_planners", [] { return names(context().planners); });
    m.def("list_scenarios", &planners::builtinScenarioNames);
    m.def(
        "parameters",
        [](const std::string &kind, const std::string &name)
        {
            if (kind == "optimizer")
                return describe(context().optimizers.parameters(name));
            if (kind == "problem")
                return describe(context().problems.parameters(name));
            if (kind == "planner")
                return describe(context().planners.parameters(name));
            throw std::invalid_argument("parameters: kind must be optimizer, problem or planner, got '" + kind + "'");
        },
        py::arg("kind"), py::arg("name"), "name -> {type, default, value, allowed, help}");
    m.def(
        "create_optimizer", [](const std::string &spec) { return context().optimizers.create(spec); }, py::arg("spec"));
    m.def(
        "create_problem", [](const std::string &spec) { return context().problems.create(spec); }, py::arg("spec"));
    m.def(
        "create_planner", [](const std::string &spec) { return context().planners.create(spec); }, py::arg("spec"));
    m.def(
        "load_scenario",
        [](const py::object &name, std::optional<unsigned> robots, std::optional<std::uint64_t> seed)
        {
            // A CommonRoad file's robots and seed as the CLI takes them: FILE.xml?robots=N&seed=S.
            std::string text = py::str(name);
            std::string query;
            if (robots)
                query += "robots=" + std::to_string(*robots);
            if (seed)
                query += (query.empty() ? "" : "&") + std::string("seed=") + std::to_string(*seed);
            if (!query.empty())
                text += (text.find('?') == std::string::npos ? "?" : "&") + query;
            return scenarioOf(py::str(text));
        },
        py::arg("name_or_path"), py::arg("robots") = py::none(), py::arg("seed") = py::none(),
        "a built-in scenario name, a scenario file (YAML or JSON) or a CommonRoad file (FILE.xml?robots=N&seed=S, "
        "or robots= and seed= given here); a str or a pathlib.Path");
    m.def(
        "lattice_problem",
        [](const py::object &scenario, const std::string &problem) -> std::shared_ptr<Problem>
        { return std::make_shared<problems::LatticeRoadmapProblem>(scenarioOf(scenario), latticeParams(problem)); },
        py::arg("scenario"), py::arg("params") = "",
        "the paper's problem on a scenario: x = (b_1, h_1, ..., b_N, h_N) -> sum of path lengths");
    m.def("solve", &solve, py::arg("scenario"), py::arg("optimizer") = "rades", py::arg("fes") = 300,
          py::arg("seed") = 1, py::arg("problem") = "",
          "junction solve: optimize the lattices of a scenario, return the validated plan");
    m.def(
        "register_optimizer",
        [](const std::string &name, py::object cls, const std::string &description)
        {
            // The optimizer planners read the registry's names when asked, so they offer it too.
            python::addPythonOptimizer(context().optimizers, name, description, std::move(cls));
        },
        py::arg("name"), py::arg("cls"), py::arg("description") = "an optimizer written in Python");
    m.def(
        "register_problem",
        [](const std::string &name, py::object cls, const std::string &description)
        { python::addPythonProblem(context().problems, name, description, std::move(cls)); },
        py::arg("name"), py::arg("cls"), py::arg("description") = "a problem written in Python");
    m.def(
        "load_plugin",
        [](const std::string &path)
        {
            PluginRegistries registries{context().optimizers, context().problems};
            registries.offer(context().planners);
            loadPlugin(path, registries);
        },
        py::arg("path"));
    m.def(
        "run_study",
        [](const std::string &path, const std::string &output, std::size_t jobs)
        {
            const StudyDefinition study = loadStudy(path, suiteOf);
            StudyRunOptions options;
            options.jobs = jobs;
            options.output = output;
            StudySummary summary;
            {
                py::gil_scoped_release release;
                summary = runStudy(study, context().problems, context().optimizers, options);
            }
            return py::dict(py::arg("results") = summary.resultsPath, py::arg("cells") = summary.cells,
                            py::arg("completed") = summary.completed, py::arg("skipped") = summary.skipped,
                            py::arg("seconds") = summary.seconds);
        },
        py::arg("path"), py::arg("output") = "", py::arg("jobs") = 1,
        "junction study: runs the missing cells of a study file, returns a summary");
    m.def(
        "read_records",
        [](const std::string &folder)
        {
            py::list out;
            const py::object loads = py::module_::import("json").attr("loads");
            for (const JsonLine &line : readJsonLines(resultsFilePath(folder)).lines)
                out.append(loads(line.text));
            return out;
        },
        py::arg("folder"), "the records of a study's (or a comparison's) results.jsonl, as dicts");
    m.def(
        "compare_minimizing",
        [](const std::vector<double> &x, const std::vector<double> &y, double alpha)
        {
            switch (stats::compareMinimizing(x, y, alpha))
            {
            case stats::Outcome::Better:
                return "+";
            case stats::Outcome::Worse:
                return "-";
            default:
                return "=";
            }
        },
        py::arg("x"), py::arg("y"), py::arg("alpha") = 0.05,
        "the reports' +/=/- verdict of x against y (costs, lower is better): rank-sum test at alpha "
        "(docs/statistics.md)");
    m.def(
        "rank_sum_p",
        [](const std::vector<double> &x, const std::vector<double> &y) { return stats::rankSumTest(x, y).pValue; },
        py::arg("x"), py::arg("y"), "two-sided p-value of the Wilcoxon rank-sum test");
    // For the embedded conformance test (tests/python): the registry Python optimizers are added to.
    m.def("_optimizer_registry", [] { return py::capsule(&context().optimizers, "junction.optimizers"); });
}
