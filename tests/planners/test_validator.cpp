#include "PlanningFixtures.h"
#include "junction/framework/AtomicFile.h"
#include "junction/planners/scenario/Solution.h"
#include "junction/planners/scenario/Validator.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

using namespace junction;
using namespace junction::planners;
using namespace junction::problems;
using namespace junction::test;

namespace
{
    /** The independent Python validator beside the checkout ($JUNCTION_VALIDATE_PY overrides), or empty. */
    std::string pythonValidator()
    {
        const char *env = std::getenv("JUNCTION_VALIDATE_PY");
        const std::string path = env != nullptr ? env : JUNCTION_SOURCE_DIR "/../shared/tools/validate.py";
        return std::filesystem::exists(path) ? path : std::string();
    }

    /** Exit code of validate.py on the solution (0 valid, 1 invalid, 2 cost mismatch). */
    int pythonVerdict(const Solution &solution, const std::string &name)
    {
        const std::string file = std::string(JUNCTION_BINARY_DIR) + "/test-validator/" + name + ".json";
        writeFileAtomically(file, solutionToJson(solution).dump(1));
        const int status = std::system(("python3 " + pythonValidator() + " " + file + " > " + file + ".out").c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    Scenario openScenario(std::vector<RobotSpec> robots)
    {
        Scenario s;
        s.name = "open";
        s.map.width = 60.0;
        s.map.height = 60.0;
        s.robots = std::move(robots);
        return s;
    }

    RobotTrajectory trajectory(const RobotSpec &r, std::vector<Waypoint> w)
    {
        return {r.id, r.length, r.width, r.maxSpeed, std::move(w)};
    }

    Solution solutionOf(const Scenario &s, std::vector<RobotTrajectory> robots)
    {
        Solution sol;
        sol.scenario = s;
        sol.feasible = true;
        sol.robots = std::move(robots);
        for (const auto &t : sol.robots)
            sol.cost += t.pathLength();
        return sol;
    }
} // namespace

TEST_CASE("validator accepts a planned solution, so does the Python validator", "[validator]")
{
    const Scenario s = crossScenario(4);
    const LatticePipeline planner(s, {});
    const LatticePlan plan = planner.plan(std::vector<double>{3, 1.5, 3, 1.5, 3, 1.5, 3, 1.5}, 3);
    REQUIRE(plan.solved);
    const Solution sol = solutionOf(s, plan.trajectories);
    const ValidationReport report = validateSolution(sol);
    CHECK(report.valid);
    CHECK(report.minClearance > 0.0);
    CHECK(report.makespan > 0.0);
    CHECK(report.totalLength == Approx(plan.cost));
    if (pythonValidator().empty())
        WARN("validate.py not found: the cross-check with the Python validator is skipped");
    else
        CHECK(pythonVerdict(sol, "planned") == 0);
}

TEST_CASE("validator catches injected collisions and violations", "[validator]")
{
    RobotSpec a = straightRobot("a", {2, 27}, {58, 27});
    RobotSpec b = straightRobot("b", {30, 2}, {30, 58});
    const Scenario s = openScenario({a, b});
    const RobotTrajectory ta = trajectory(a, {{0, a.start}, {56, a.goal}});
    const bool checkPython = !pythonValidator().empty();

    SECTION("crossing the centre at the same time")
    {
        // b leaves at t = 3 and meets a at (30, 27) at t = 28.
        const RobotTrajectory tb = trajectory(b, {{0, b.start}, {3, b.start}, {59, b.goal}});
        const ValidationReport r = validateTrajectories(s, {ta, tb});
        CHECK_FALSE(r.valid);
        CHECK(r.reason.find("robots a and b overlap") != std::string::npos);
        if (checkPython)
            CHECK(pythonVerdict(solutionOf(s, {ta, tb}), "crossing") == 1);
        // Waiting until a has passed makes it valid.
        const RobotTrajectory late = trajectory(b, {{0, b.start}, {35, b.start}, {91, b.goal}});
        const ValidationReport ok = validateTrajectories(s, {ta, late});
        CHECK(ok.valid);
        CHECK(ok.minClearance > 0.0);
        if (checkPython)
            CHECK(pythonVerdict(solutionOf(s, {ta, late}), "waiting") == 0);
    }
    SECTION("a corner clipped for a tiny fraction of a time unit")
    {
        // c stands at (30, 30); d sweeps north past its corner at speed 100, overlapping 0.1 deep
        // for about 0.016 time units.
        RobotSpec c = straightRobot("c", {30, 30}, {30, 30});
        c.start.theta = c.goal.theta = 0.0;
        RobotSpec d;
        d.id = "d";
        d.maxSpeed = 100.0;
        d.start = {33.1, 20.0, 0.0};
        d.goal = {33.1, 40.0, 0.0};
        const Scenario sd = openScenario({c, d});
        const RobotTrajectory tc = trajectory(c, {{0, c.start}});
        const RobotTrajectory td = trajectory(d, {{10.0, d.start}, {10.2, d.goal}});
        const ValidationReport r = validateTrajectories(sd, {tc, td});
        CHECK_FALSE(r.valid);
        CHECK(r.reason.find("overlap") != std::string::npos);
        // 0.05 further right, d passes 0.05 from c's corner.
        RobotSpec e = d;
        e.start.x = e.goal.x = 33.25;
        const ValidationReport clear =
            validateTrajectories(openScenario({c, e}), {tc, trajectory(e, {{10.0, e.start}, {10.2, e.goal}})});
        CHECK(clear.valid);
        CHECK(clear.minClearance == Approx(0.05).margin(1e-9));
    }
    SECTION("speed, start, goal, map and obstacles")
    {
        const RobotTrajectory tb = trajectory(b, {{0, b.start}, {100, b.start}, {156, b.goal}});
        CHECK(validateTrajectories(s, {ta, tb}).valid);
        const ValidationReport fast = validateTrajectories(s, {trajectory(a, {{0, a.start}, {50, a.goal}}), tb});
        CHECK(fast.reason.find("faster than its maximum speed") != std::string::npos);
        const ValidationReport shortGoal =
            validateTrajectories(s, {trajectory(a, {{0, a.start}, {50, {50, 27, 0}}}), tb});
        CHECK(shortGoal.reason.find("does not end at its goal") != std::string::npos);
        const ValidationReport lateStart =
            validateTrajectories(s, {trajectory(a, {{0, {3, 27, 0}}, {55, a.goal}}), tb});
        CHECK(lateStart.reason.find("does not start at its start") != std::string::npos);
        CHECK(validateTrajectories(s, {ta}).reason.find("1 trajectories for 2 robots") != std::string::npos);

        // A detour leaving the map and one through an obstacle.
        const RobotTrajectory out = trajectory(a, {{0, a.start}, {50, {30, 59.9, 0}}, {100, a.goal}});
        CHECK(validateTrajectories(s, {out, tb}).reason.find("leaves the map") != std::string::npos);
        Scenario blocked = s;
        blocked.map.obstacles = {{{40, 30}, {45, 30}, {45, 35}, {40, 35}}};
        const RobotTrajectory through =
            trajectory(a, {{0, a.start}, {30, {30, 31, 0}}, {60, {50, 31, 0}}, {70, a.goal}});
        CHECK(validateTrajectories(blocked, {through, tb}).reason.find("overlaps obstacle 0") != std::string::npos);
        if (checkPython)
        {
            CHECK(pythonVerdict(solutionOf(s, {trajectory(a, {{0, a.start}, {50, a.goal}}), tb}), "fast") == 1);
            CHECK(pythonVerdict(solutionOf(blocked, {through, tb}), "obstacle") == 1);
        }
    }
}

TEST_CASE("validator measures clearance exactly", "[validator]")
{
    // Two robots side by side, centres 1.8 apart: a gap of exactly 1.0; 1.0 from the border too.
    RobotSpec a = straightRobot("a", {2.6, 30}, {2.6, 30});
    RobotSpec b = straightRobot("b", {2.6, 31.8}, {2.6, 31.8});
    a.start.theta = a.goal.theta = b.start.theta = b.goal.theta = 0.0;
    const Scenario s = openScenario({a, b});
    const ValidationReport r = validateTrajectories(s, {trajectory(a, {{0, a.start}}), trajectory(b, {{0, b.start}})});
    CHECK(r.valid);
    CHECK(r.minClearance == Approx(1.0));
    CHECK(r.minMapClearance == Approx(1.0));
}

TEST_CASE("solution.json round trip and validateSolution", "[validator]")
{
    const Scenario s = crossScenario(2);
    const LatticePipeline planner(s, {});
    const LatticePlan plan = planner.plan(std::vector<double>{3, 1.5, 3, 1.5}, 5);
    REQUIRE(plan.solved);
    Solution sol = solutionOf(s, plan.trajectories);
    sol.x = {3, 1.5, 3, 1.5};
    sol.seeds["run"] = 5;
    sol.metrics["makespan"] = plan.validation.makespan;
    sol.extra["optimizer"] = "random-search";
    const nlohmann::json j = solutionToJson(sol);
    const Solution back = solutionFromJson(nlohmann::json::parse(j.dump()), "mem.json");
    CHECK(back.scenario.robots.size() == 2);
    CHECK(back.x == sol.x);
    CHECK(back.seeds.at("run") == 5);
    CHECK(back.extra.at("optimizer") == "random-search");
    REQUIRE(back.robots.size() == 2);
    CHECK(back.robots[1].waypoints.size() == sol.robots[1].waypoints.size());
    CHECK(validateSolution(back).valid);

    Solution wrongCost = back;
    wrongCost.cost += 1.0;
    CHECK(validateSolution(wrongCost).reason.find("claimed cost") != std::string::npos);
    Solution infeasible = back;
    infeasible.feasible = false;
    CHECK(validateSolution(infeasible).reason.find("marked infeasible") != std::string::npos);

    nlohmann::json bad = j;
    bad["robots"][0]["trajectory"][1] = {1.0, 2.0};
    CHECK_THROWS_WITH(solutionFromJson(bad, "bad.json"),
                      Catch::Contains("bad.json: robots[0].trajectory[1]: expected [t, x, y, theta]"));
    bad = j;
    bad.erase("robots");
    CHECK_THROWS_WITH(solutionFromJson(bad, "bad.json"), Catch::Contains("bad.json: robots: missing"));
}
