"""The Python module `junction` (docs/python.md), run by ctest with Debian's pytest."""

import math
import threading
import time

import numpy as np
import pytest

import junction
import pyde


def test_registries_list_what_the_cli_lists():
    assert "rades" in junction.list_optimizers()
    assert {"lattice", "sphere"} <= set(junction.list_problems())
    assert {"dRRT*", "RRTConnect", "PP"} <= set(junction.list_planners())
    assert "paper-6" in junction.list_scenarios()
    f = junction.parameters("optimizer", "rades")["F"]
    assert f["type"] == "real" and f["help"]


def test_create_by_spec_validates_parameters():
    rades = junction.create_optimizer("rades:F=0.7")
    assert rades.name == "rades" and rades.params["F"] == 0.7
    with pytest.raises(ValueError, match="no_such"):
        junction.create_optimizer("rades:no_such=1")
    with pytest.raises(ValueError, match="unknown optimizer 'nope'"):
        junction.create_optimizer("nope")
    planner = junction.create_planner("RRTstar:range=5")
    assert planner.name == "RRTstar" and planner.params["range"] == 5.0


def test_analytic_problem_and_minimize():
    sphere = junction.create_problem("sphere:dim=3")
    assert sphere.dimension == 3
    assert sphere.evaluate([0.0, 0.0, 0.0]).cost == 0.0
    run = junction.create_optimizer("rades").minimize(sphere, fes=500, seed=3)
    again = junction.create_optimizer("rades").minimize(sphere, fes=500, seed=3)
    assert run.evaluations == 500 and len(run.trace) == 500
    assert run.x == again.x and run.cost == again.cost
    assert run.cost < sphere.evaluate([u for u in sphere.upper]).cost
    with pytest.raises(ValueError, match="outside the bounds"):
        sphere.evaluate([0.0])


def test_scenario_and_lattice_problem_at_x():
    s = junction.load_scenario("paper-1")
    assert s.name == "paper-1" and len(s.robots) == 2 and s.size[0] > 0
    assert s.to_json()["name"] == "paper-1"
    problem = junction.lattice_problem(s, "iterations=2000")
    assert problem.dimension == 4
    x = [0.5 * (lo + hi) for lo, hi in zip(problem.lower, problem.upper)]
    e = problem.evaluate(x)
    assert e.feasible and math.isfinite(e.cost) and e.cost > 0
    with pytest.raises(RuntimeError, match="no_such_scenario"):
        junction.load_scenario("no_such_scenario")


def test_solve_returns_trajectories_as_arrays_and_every_measure(tmp_path):
    r = junction.solve("paper-1", optimizer="rades", fes=20, seed=1)
    assert r.feasible and r.evaluations == 20
    assert r.cost == pytest.approx(sum(np.hypot(np.diff(w[:, 1]), np.diff(w[:, 2])).sum()
                                       for w in r.trajectories.values()), rel=1e-9)
    for rid, w in r.trajectories.items():
        assert w.shape[1] == 4 and np.all(np.diff(w[:, 0]) >= 0)
        mid = 0.5 * (w[0, 0] + w[-1, 0])
        k = np.searchsorted(w[:, 0], mid, side="right") - 1
        s = (mid - w[k, 0]) / (w[k + 1, 0] - w[k, 0])
        assert r.pose_at(rid, mid)[:2] == pytest.approx(list(w[k, 1:3] + s * (w[k + 1, 1:3] - w[k, 1:3])), abs=1e-9)
    assert r.makespan == pytest.approx(max(w[-1, 0] for w in r.trajectories.values()))
    assert r.min_clearance > 0 and "sum of lengths" in r.measures
    r.write_viewer(str(tmp_path / "plan.html"))
    r.write_solution(str(tmp_path / "solution.json"))
    assert 'id="junction-data"' in (tmp_path / "plan.html").read_text()


class Quadratic:
    """A problem written in Python: (x - c)^2 summed, feasible below a cost."""
    parameters = {"dim": (3, 1, 50, "dimension"), "centre": (0.25, -1.0, 1.0, "the optimum's coordinates")}

    def __init__(self, params):
        self.lower = [-1.0] * params["dim"]
        self.upper = [1.0] * params["dim"]
        self.c = params["centre"]

    def evaluate(self, x):
        cost = sum((v - self.c) ** 2 for v in x)
        return cost, True, {"norm": math.sqrt(cost)}


class Raising:
    def __init__(self, params):
        pass

    def search(self, problem, rng):
        problem.evaluate(problem.lower)
        raise ValueError("this optimizer gave up")


def setup_module():
    pyde.register()
    junction.register_problem("py.quadratic", Quadratic)
    junction.register_optimizer("py.raising", Raising)


def test_python_optimizer_runs_through_the_registry():
    assert "py.de" in junction.list_optimizers()
    de = junction.create_optimizer("py.de:NP=10")
    assert de.params == {"NP": 10, "F_min": 0.4, "F_max": 0.9, "CR": 0.9}
    run = de.minimize(junction.create_problem("sphere:dim=4"), fes=600, seed=5)
    again = junction.create_optimizer("py.de:NP=10").minimize(junction.create_problem("sphere:dim=4"), fes=600, seed=5)
    assert run.evaluations == 600 and run.x == again.x
    with pytest.raises(ValueError, match="NP"):
        junction.create_optimizer("py.de:NP=1")
    # The same registry serves solve (and the optimizer planner).
    r = junction.solve("paper-1", optimizer="py.de:NP=4", fes=12, seed=2)
    assert r.feasible and r.optimizer == "py.de"
    assert junction.create_planner("OptimizerPlanner:optimizer=py.de").params["optimizer"] == "py.de"


def test_python_problem_runs_through_the_registry():
    q = junction.create_problem("py.quadratic:dim=2,centre=0.5")
    e = q.evaluate([0.5, 0.5])
    assert e.cost == 0.0 and e.feasible and e.metrics == {"norm": 0.0}
    run = junction.create_optimizer("rades").minimize(q, fes=400, seed=1)
    assert run.cost < 1e-3


def test_python_exceptions_become_errors_not_crashes():
    with pytest.raises(RuntimeError, match="py.raising: Python error: ValueError: this optimizer gave up"):
        junction.create_optimizer("py.raising").minimize(junction.create_problem("sphere:dim=2"), fes=10)

    class BadProblem(Quadratic):
        def evaluate(self, x):
            raise KeyError("broken")

    junction.register_problem("py.bad", BadProblem)
    with pytest.raises(RuntimeError, match="py.bad: Python error: KeyError"):
        junction.create_optimizer("rades").minimize(junction.create_problem("py.bad"), fes=10)
    with pytest.raises(ValueError, match="search"):
        junction.register_optimizer("py.nosearch", Quadratic)
    with pytest.raises(ValueError, match="already registered"):
        junction.register_optimizer("rades", Raising)


def test_the_gil_is_released_while_solving():
    ticks = 0
    done = threading.Event()

    def work():
        junction.solve("paper-1", optimizer="rades", fes=40, seed=1)
        done.set()

    thread = threading.Thread(target=work)
    start = time.perf_counter()
    thread.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    thread.join()
    elapsed = time.perf_counter() - start
    # With the GIL held by solve, this thread could not run until the end.
    assert ticks > 0.2 * elapsed / 0.001, (ticks, elapsed)


def test_a_study_with_python_components_and_its_records(tmp_path):
    study = tmp_path / "study.yaml"
    study.write_text("name: mixed\nproblems: ['sphere:dim=3', 'py.quadratic:dim=3']\n"
                     "optimizers: [rades, {label: PyDE, spec: 'py.de:NP=8'}]\n"
                     "runs: 2\nbudget: 100\nseed: 1\n")
    summary = junction.run_study(str(study), str(tmp_path / "out"), jobs=2)
    assert summary["completed"] == 8
    records = junction.read_records(str(tmp_path / "out"))
    assert len(records) == 8
    assert {r["optimizer"] for r in records} == {"rades", "PyDE"}
    assert all(r["evaluations"] <= 100 for r in records)


COMMONROAD = "/work/shared/commonroad/ZAM_Intersection-1_1_T-1.xml"


@pytest.mark.skipif(not __import__("os").path.exists(COMMONROAD),
                    reason=f"no CommonRoad data at {COMMONROAD} (the shared data set of docs/scenarios.md)")
def test_a_commonroad_scenario_loads_as_the_cli_reads_it():
    import pathlib
    query = junction.load_scenario(COMMONROAD + "?robots=3&seed=2")
    keywords = junction.load_scenario(pathlib.Path(COMMONROAD), robots=3, seed=2)
    assert len(query.robots) == 3
    assert query.to_json() == keywords.to_json()
    assert junction.load_scenario(COMMONROAD, robots=3, seed=5).to_json() != query.to_json()
    result = junction.solve(query, optimizer="rades", fes=10, seed=1)
    assert result.feasible and result.cost > 0 and len(result.trajectories) == 3
    with pytest.raises((ValueError, RuntimeError), match="at least one robot"):
        junction.load_scenario(COMMONROAD, robots=0)
