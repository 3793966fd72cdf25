// junction compare through the cell runner: SIGKILLed after its first finished run, or left with a
// records file cut inside a record, it is started again and every run ends up in the records once
// and in runs.csv; a folder is extended by more runs and planners, and refuses dropped ones.
#include "CommandRunner.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using junction::test::fileLines;
using junction::test::runJunction;
using junction::test::slurp;
using junction::test::spawnJunction;

TEST_CASE("junction compare killed after its first run resumes without losing or repeating a run", "[cli][compare]")
{
    const std::string dir = std::string(JUNCTION_BINARY_DIR) + "/test-output/compare-kill";
    std::filesystem::remove_all(dir);
    const std::string results = dir + "/results.jsonl";
    // RRT* uses its whole time limit, so the kill lands between the first and the last run.
    const std::vector<std::string> args = {"compare", "--scenario", "paper-1", "--planners", "RRTstar,PP", "--time",
                                           "0.5",     "--runs",     "2",       "--out",      dir};
    const pid_t pid = spawnJunction(args);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (fileLines(results).empty() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ::kill(pid, SIGKILL);
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    REQUIRE(WIFSIGNALED(status));
    const std::size_t saved = fileLines(results).size();
    REQUIRE(saved >= 1);
    CHECK(saved < 4);

    const auto r = runJunction("compare --scenario paper-1 --planners RRTstar,PP --time 0.5 --runs 2 --out " + dir);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("resumed: " + std::to_string(saved) + " of 4 runs") != std::string::npos);
    std::set<std::string> keys;
    for (const std::string &line : fileLines(results))
    {
        const auto j = nlohmann::json::parse(line);
        CHECK(keys.insert(j.at("planner").get<std::string>() + "#" + std::to_string(j.at("run").get<int>())).second);
    }
    CHECK(keys == std::set<std::string>{"RRTstar#0", "RRTstar#1", "PP#0", "PP#1"});
    const std::vector<std::string> csv = fileLines(dir + "/runs.csv");
    REQUIRE(csv.size() == 5);
    CHECK(csv[1].rfind("paper-1,2,RRTstar,0,", 0) == 0);
    CHECK(csv[2].rfind("paper-1,2,RRTstar,1,", 0) == 0);
    CHECK(csv[3].rfind("paper-1,2,PP,0,", 0) == 0);
    CHECK(csv[4].rfind("paper-1,2,PP,1,", 0) == 0);
    CHECK(slurp(dir + "/paper-1.log").find("geometric_RRTstar") != std::string::npos);

    // Other settings on the same folder are refused, naming the option.
    const auto other = runJunction("compare --scenario paper-1 --planners RRTstar,PP --time 1 --runs 2 --out " + dir);
    CHECK(other.exitCode == 1);
    CHECK(other.err.find("--time") != std::string::npos);
}

TEST_CASE("junction compare resumes from a records file cut inside a record, and extends a folder", "[cli][compare]")
{
    const std::string root = std::string(JUNCTION_BINARY_DIR) + "/test-output/compare-resume";
    std::filesystem::remove_all(root);
    const std::string whole = root + "/whole", cut = root + "/cut";
    const std::string args = "compare --scenario paper-1 --planners 'dRRT*,PP' --time 0.5 --runs 2 --out ";
    REQUIRE(runJunction(args + whole).exitCode == 0);
    const std::vector<std::string> records = fileLines(whole + "/results.jsonl");
    REQUIRE(records.size() == 4);

    // Killed while it wrote its third record: two complete lines and half of one.
    std::filesystem::create_directories(cut);
    std::filesystem::copy_file(whole + "/compare.json", cut + "/compare.json");
    {
        std::ofstream out(cut + "/results.jsonl", std::ios::binary);
        out << records[0] << "\n" << records[1] << "\n" << records[2].substr(0, 40);
    }
    const auto resumed = runJunction(args + cut);
    INFO(resumed.err);
    REQUIRE(resumed.exitCode == 0);
    CHECK(resumed.out.find("resumed: 2 of 4 runs") != std::string::npos);
    const std::vector<std::string> after = fileLines(cut + "/results.jsonl");
    REQUIRE(after.size() == 4);
    CHECK(after[0] == records[0]); // kept as they were
    CHECK(after[1] == records[1]);
    std::set<std::string> keys;
    for (const std::string &line : after)
    {
        const auto j = nlohmann::json::parse(line);
        CHECK(keys.insert(j.at("planner").get<std::string>() + "#" + std::to_string(j.at("run").get<int>())).second);
        CHECK(j.at("validated").get<bool>());
        CHECK(j.at("sum_path_length").get<double>() == Approx(72.0));
    }
    CHECK(keys == std::set<std::string>{"dRRT*#0", "dRRT*#1", "PP#0", "PP#1"});
    const std::vector<std::string> csv = fileLines(cut + "/runs.csv");
    REQUIRE(csv.size() == 5);
    CHECK(csv[1].rfind("paper-1,2,dRRT*,0,Exact solution,1,1,", 0) == 0);
    CHECK(csv[2].rfind("paper-1,2,dRRT*,1,Exact solution,1,1,", 0) == 0);
    CHECK(csv[3].rfind("paper-1,2,PP,0,Exact solution,1,1,", 0) == 0);
    CHECK(csv[4].rfind("paper-1,2,PP,1,Exact solution,1,1,", 0) == 0);
    CHECK(slurp(cut + "/paper-1.log").find("2 runs per planner") != std::string::npos);

    // The same again runs nothing; more runs and a planner run only the new cells.
    CHECK(runJunction(args + cut).out.find("resumed: 4 of 4 runs") != std::string::npos);
    const auto extended =
        runJunction("compare --scenario paper-1 --planners 'dRRT*,PP,RRTConnect' --time 0.5 --runs 3 --out " + cut);
    REQUIRE(extended.exitCode == 0);
    CHECK(extended.out.find("resumed: 4 of 9 runs") != std::string::npos);
    CHECK(fileLines(cut + "/results.jsonl").size() == 9);
    CHECK(fileLines(cut + "/runs.csv").size() == 10);
    // Dropping a planner is refused, and nothing is rewritten.
    const auto dropped = runJunction("compare --scenario paper-1 --planners PP --time 0.5 --runs 3 --out " + cut);
    CHECK(dropped.exitCode == 1);
    CHECK(dropped.err.find("is not a cell of this comparison") != std::string::npos);
    CHECK(fileLines(cut + "/runs.csv").size() == 10);
}

TEST_CASE("junction compare on a folder another process writes to is refused, naming the folder", "[cli][compare]")
{
    const std::string dir = std::string(JUNCTION_BINARY_DIR) + "/test-output/compare-locked";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    // This process holds the runner's lock as a running compare would.
    const int fd = ::open((dir + "/.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    REQUIRE(fd >= 0);
    REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
    const auto r = runJunction("compare --scenario paper-1 --planners PP --runs 1 --out " + dir);
    ::close(fd);
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("another junction process (study, compare or bench) is writing to '" + dir + "'") !=
          std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir + "/results.jsonl"));
}
