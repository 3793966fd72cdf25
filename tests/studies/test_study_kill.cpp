// Kills `junction study` with SIGKILL while it writes results, restarts it, and checks that the
// final results equal those of an uninterrupted run: nothing lost, nothing duplicated.
#include "CommandRunner.h"
#include "StudyTesting.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/study/StudyRunner.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <fstream>
#include <signal.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace junction;
using namespace junction::test;

namespace
{
    const std::string kJunction = std::string(JUNCTION_BINARY_DIR) + "/cli/junction";

    pid_t spawnStudy(const std::string &studyFile, const std::string &output, const std::string &jobs)
    {
        return test::spawnJunction({"study", studyFile, "--output", output, "--jobs", jobs});
    }

    std::size_t countLines(const std::string &path)
    {
        return test::fileLines(path).size();
    }

    /** SIGKILLs the study once the results file has at least `lines` lines; false if it finished first. */
    bool killAfter(pid_t pid, const std::string &results, std::size_t lines)
    {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (std::chrono::steady_clock::now() < deadline)
        {
            if (countLines(results) >= lines)
            {
                ::kill(pid, SIGKILL);
                return test::waitExit(pid) == -SIGKILL;
            }
            int status = 0;
            if (::waitpid(pid, &status, WNOHANG) == pid)
                return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        ::kill(pid, SIGKILL);
        test::waitExit(pid);
        FAIL("the study wrote no results within 60 s");
        return false;
    }
} // namespace

TEST_CASE("a study killed with SIGKILL and restarted loses and duplicates no run", "[studies][kill]")
{
    REQUIRE(::access(kJunction.c_str(), X_OK) == 0);
    ScratchDir dir("kill");
    // 90 runs of about 10 ms each: long enough to be killed in the middle, several times.
    const std::string file = dir.file("study.yaml");
    writeFileAtomically(file, "problems: ['rastrigin:dim=20', 'ackley:dim=20', 'griewank:dim=20']\n"
                              "optimizers: [random-search]\nruns: 30\nbudget: 10000\nseed: 11\n");
    const std::string killed = dir.file("killed"), reference = dir.file("reference");

    REQUIRE(test::waitExit(spawnStudy(file, reference, "1")) == 0);
    const auto expected = canonicalRecords(resultsFilePath(reference));
    REQUIRE(expected.size() == 90);

    int kills = 0;
    for (std::size_t target : {5u, 30u, 60u})
    {
        const pid_t pid = spawnStudy(file, killed, "2");
        if (killAfter(pid, resultsFilePath(killed), target))
            ++kills;
    }
    CHECK(kills >= 2); // the study was interrupted, not merely rerun
    const std::size_t beforeRestart = readResults(resultsFilePath(killed)).records.size();
    CHECK(beforeRestart < 90);

    REQUIRE(test::waitExit(spawnStudy(file, killed, "2")) == 0);
    CHECK(countLines(resultsFilePath(killed)) == 90);
    CHECK(canonicalRecords(resultsFilePath(killed)) == expected);
}

TEST_CASE("two studies cannot write to one folder at once", "[studies][kill]")
{
    REQUIRE(::access(kJunction.c_str(), X_OK) == 0);
    ScratchDir dir("lock");
    const std::string file = dir.file("study.yaml");
    writeFileAtomically(file, "problems: ['rastrigin:dim=20']\noptimizers: [random-search]\nruns: 200\n"
                              "budget: 40000\n");
    const std::string out = dir.file("out");
    const pid_t first = spawnStudy(file, out, "1");
    while (countLines(resultsFilePath(out)) < 1)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const int second = test::waitExit(spawnStudy(file, out, "1"));
    ::kill(first, SIGKILL);
    test::waitExit(first);
    CHECK(second == 1);
}
