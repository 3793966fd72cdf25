#include "CommandRunner.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

using junction::test::runJunction;

TEST_CASE("optimize prints a result for the issue's reference command", "[cli]")
{
    const auto r = runJunction("optimize --problem sphere:dim=10 --optimizer random-search --fes 1000");
    CHECK(r.exitCode == 0);
    CHECK(r.out.find("evaluations  1000 / 1000") != std::string::npos);
    CHECK(r.out.find("best f") != std::string::npos);
}

TEST_CASE("optimize is deterministic by seed and writes JSON atomically", "[cli]")
{
    const std::string dir = std::string(JUNCTION_BINARY_DIR) + "/tests/cli-json";
    std::filesystem::remove_all(dir);
    const auto a = runJunction("optimize --problem rastrigin:dim=4 --fes 300 --seed 5 --json " + dir + "/a.json");
    const auto b = runJunction("optimize --problem rastrigin:dim=4 --fes 300 --seed 5 --json " + dir + "/b.json");
    const auto c = runJunction("optimize --problem rastrigin:dim=4 --fes 300 --seed 6");
    REQUIRE(a.exitCode == 0);
    REQUIRE(b.exitCode == 0);
    const auto ja = nlohmann::json::parse(junction::test::slurp(dir + "/a.json"));
    const auto jb = nlohmann::json::parse(junction::test::slurp(dir + "/b.json"));
    CHECK(ja["best_cost"] == jb["best_cost"]);
    CHECK(ja["trace"].size() == 300);
    CHECK(ja["seed"] == 5);
    const auto bestLine = [](const std::string &out) { return out.substr(out.find("best f")); };
    CHECK(bestLine(a.out).substr(0, 40) != bestLine(c.out).substr(0, 40));
    for (const auto &entry : std::filesystem::directory_iterator(dir))
        CHECK(entry.path().filename().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("bad input exits non-zero with a one-line message", "[cli]")
{
    struct Case
    {
        const char *args;
        const char *message;
    };
    const Case cases[] = {
        {"optimize --problem cube", "junction: error: unknown problem 'cube'; known: "},
        {"optimize --problem sphere:dim=0", "sphere: parameter dim='0' is invalid; expected an integer in [1, 10000]"},
        {"optimize --problem sphere --optimizer random-search:x=1", "random-search: unknown parameter 'x'"},
        {"optimize --problem sphere --optimizer nothing", "unknown optimizer 'nothing'"},
        {"optimize --problem sphere --fes 0", "--fes: must be >= 1, got 0"},
        {"list robots", "robots"},
        {"--plugin /no/such.so list optimizers", "/no/such.so"},
    };
    for (const auto &c : cases)
    {
        INFO(c.args);
        const auto r = runJunction(c.args);
        CHECK(r.exitCode != 0);
        CHECK(r.err.find(c.message) != std::string::npos);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') <= 2);
    }
}

TEST_CASE("help lists every subcommand", "[cli]")
{
    const auto r = runJunction("--help");
    CHECK(r.exitCode == 0);
    CHECK(r.out.find("optimize") != std::string::npos);
    CHECK(r.out.find("list") != std::string::npos);
    CHECK(r.out.find("--plugin") != std::string::npos);
}
