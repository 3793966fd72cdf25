#include "CommandRunner.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

using junction::test::runJunction;
using junction::test::slurp;

TEST_CASE("junction solve writes a validated solution with its summary and pictures", "[cli][solve]")
{
    const std::string dir = std::string(JUNCTION_BINARY_DIR) + "/test-output/solve-command";
    std::filesystem::remove_all(dir);
    const auto r = runJunction("solve --scenario paper-2 --optimizer random-search --fes 12 --seed 3 --out " + dir);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    for (const char *file : {"solution.json", "summary.json", "lattices.svg", "trajectories.svg", "snapshots.svg"})
        CHECK(std::filesystem::exists(dir + "/" + file));
    const auto solution = nlohmann::json::parse(slurp(dir + "/solution.json"));
    CHECK(solution["feasible"] == true);
    CHECK(solution["scenario"]["name"] == "paper-2");
    CHECK(solution["robots"].size() == 3);
    CHECK(solution["x"].size() == 6);
    CHECK(solution["seeds"]["run"] == 3);
    CHECK(solution["metrics"].contains("makespan"));
    CHECK(solution["metrics"].contains("min_clearance"));
    CHECK(solution["versions"]["ompl"] == "1.5.2");
    const auto summary = nlohmann::json::parse(slurp(dir + "/summary.json"));
    CHECK(summary["evaluations"] == 12);
    CHECK(summary["trace"].size() == 12);
    CHECK(summary["cost"] == solution["cost"]);
    CHECK(slurp(dir + "/snapshots.svg").find("<svg") != std::string::npos);

    const auto ok = runJunction("validate " + dir + "/solution.json");
    CHECK(ok.exitCode == 0);
    CHECK(ok.out.find("valid: 3 robots") != std::string::npos);

    // The same run again gives the same cost.
    const auto again =
        runJunction("solve --scenario paper-2 --optimizer random-search --fes 12 --seed 3 --out " + dir + "2");
    REQUIRE(again.exitCode == 0);
    CHECK(nlohmann::json::parse(slurp(dir + "2/solution.json"))["cost"] == solution["cost"]);

    // A robot teleported onto another's path: validate fails with the reason, exit 1.
    auto broken = solution;
    auto &trajectory = broken["robots"][1]["trajectory"];
    trajectory = nlohmann::json::array({trajectory.front(), trajectory.back()});
    trajectory[1][0] = 1.0; // reaches its goal in one time unit
    std::ofstream(dir + "/broken.json") << broken.dump();
    const auto bad = runJunction("validate " + dir + "/broken.json");
    CHECK(bad.exitCode == 1);
    CHECK(bad.err.find("invalid: robot") != std::string::npos);
    CHECK(bad.err.find("faster than its maximum speed") != std::string::npos);
}

TEST_CASE("junction solve and validate fail cleanly on bad input", "[cli][solve]")
{
    const std::string dir = std::string(JUNCTION_BINARY_DIR) + "/test-output/solve-bad";
    std::filesystem::remove_all(dir);
    const auto unknown = runJunction("solve --scenario no-such-scenario --fes 5 --out " + dir);
    CHECK(unknown.exitCode == 1);
    CHECK(unknown.err.find("no-such-scenario") != std::string::npos);
    CHECK(std::count(unknown.err.begin(), unknown.err.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(dir));
    const auto badParam = runJunction("solve --scenario paper-1 --fes 5 --problem iterations=0 --out " + dir);
    CHECK(badParam.exitCode == 1);
    CHECK(badParam.err.find("iterations") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir));
    const auto missing = runJunction("validate " + dir + "/nothing.json");
    CHECK(missing.exitCode == 1);
    CHECK(missing.err.find("cannot read the solution file") != std::string::npos);
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/half.json") << "{\"scenario\": {";
    const auto half = runJunction("validate " + dir + "/half.json");
    CHECK(half.exitCode == 1);
    CHECK(half.err.find("not valid JSON") != std::string::npos);
}

TEST_CASE("junction solve without a feasible x says how many robots came home and names the seed", "[cli][solve]")
{
    // 16 robots: 2 unseeded evaluations of dRRT* leave robots short of their goals.
    const std::string dir = std::string(JUNCTION_BINARY_DIR) + "/test-output/solve-infeasible";
    std::filesystem::remove_all(dir);
    const auto r = runJunction("solve --scenario grid-2x2-16 --fes 2 --seed 1 --out " + dir);
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("no feasible solution for grid-2x2-16 within 2 evaluations") != std::string::npos);
    CHECK(r.err.find("of 16 robots home: --problem seed=pp") != std::string::npos);
    CHECK(std::filesystem::exists(dir + "/summary.json"));
    CHECK_FALSE(std::filesystem::exists(dir + "/solution.json"));

    // Seeded, the same budget is feasible, and the hint is not needed.
    const auto seeded = runJunction("solve --scenario grid-2x2-16 --fes 2 --seed 1 --problem seed=pp --out " + dir);
    INFO(seeded.err);
    CHECK(seeded.exitCode == 0);
    CHECK(std::filesystem::exists(dir + "/solution.json"));
}
