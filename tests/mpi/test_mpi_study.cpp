// `mpirun -np K junction study FILE`: the ranks' records equal a one-thread run's, record for record,
// with threads inside the ranks too; a rank killed mid-study loses and duplicates nothing on rerun.
#include "CommandRunner.h"
#include "StudyTesting.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/study/CellRunner.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <signal.h>
#include <thread>

using namespace junction;
using namespace junction::test;

namespace
{
    const std::string kJunction = std::string(JUNCTION_BINARY_DIR) + "/cli/junction";

    /** Starts `mpirun --oversubscribe -np <ranks> junction study FILE -o OUT --jobs J` with `mark`
        in the ranks' environment (to find them), output to /dev/null; returns mpirun's pid. */
    pid_t spawnMpiStudy(int ranks, const std::string &file, const std::string &out, int jobs, const std::string &mark)
    {
        // Tests run as root in CI; OpenMPI refuses that unless told.
        ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
        ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
        ::setenv("JUNCTION_TEST_MARK", mark.c_str(), 1);
        std::vector<std::string> args = {JUNCTION_MPIEXEC,
                                         "--oversubscribe",
                                         "-np",
                                         std::to_string(ranks),
                                         kJunction,
                                         "study",
                                         file,
                                         "--output",
                                         out,
                                         "--jobs",
                                         std::to_string(jobs)};
        const pid_t pid = spawnProgram(std::move(args));
        ::unsetenv("JUNCTION_TEST_MARK");
        return pid;
    }

    /** The pid of the rank started with `mark`, read from /proc; 0 while there is none. */
    pid_t findRank(const std::string &mark, int rank)
    {
        const std::string wantMark = "JUNCTION_TEST_MARK=" + mark,
                          wantRank = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
        for (const auto &entry : std::filesystem::directory_iterator("/proc"))
        {
            const std::string name = entry.path().filename();
            if (name.find_first_not_of("0123456789") != std::string::npos)
                continue;
            std::ifstream in(entry.path() / "environ");
            bool hasMark = false, hasRank = false;
            for (std::string var; std::getline(in, var, '\0');)
            {
                hasMark = hasMark || var == wantMark;
                hasRank = hasRank || var == wantRank;
            }
            if (hasMark && hasRank)
                return static_cast<pid_t>(std::stol(name));
        }
        return 0;
    }

    std::string writeStudy(ScratchDir &dir, const std::string &text)
    {
        const std::string file = dir.file("study.yaml");
        writeFileAtomically(file, text);
        return file;
    }
} // namespace

TEST_CASE("mpirun -np 3: the records equal a --jobs 1 run's, also with 2 threads per rank", "[mpi]")
{
    REQUIRE(::access(kJunction.c_str(), X_OK) == 0);
    ScratchDir dir("mpi-same");
    const std::string file = writeStudy(dir, "problems: ['sphere:dim=5', 'rastrigin:dim=5', 'ackley:dim=5']\n"
                                             "optimizers: [rades, derand, random-search]\nruns: 4\nbudget: 2000\n"
                                             "seed: 5\n");
    const std::string reference = dir.file("reference");
    REQUIRE(waitExit(spawnJunction({"study", file, "--output", reference, "--jobs", "1"})) == 0);
    const auto expected = canonicalRecords(resultsFilePath(reference));
    REQUIRE(expected.size() == 36);

    const std::string threeRanks = dir.file("three-ranks");
    REQUIRE(waitExit(spawnMpiStudy(3, file, threeRanks, 1, "same-1")) == 0);
    CHECK(canonicalRecords(resultsFilePath(threeRanks)) == expected);

    const std::string twoByTwo = dir.file("two-ranks-two-jobs");
    REQUIRE(waitExit(spawnMpiStudy(2, file, twoByTwo, 2, "same-2")) == 0);
    CHECK(canonicalRecords(resultsFilePath(twoByTwo)) == expected);
}

TEST_CASE("mpirun: a rank killed mid-study, then a rerun: nothing lost, nothing duplicated", "[mpi][kill]")
{
    REQUIRE(::access(kJunction.c_str(), X_OK) == 0);
    ScratchDir dir("mpi-kill");
    // 90 runs of about 10 ms each.
    const std::string file = writeStudy(dir, "problems: ['rastrigin:dim=20', 'ackley:dim=20', 'griewank:dim=20']\n"
                                             "optimizers: [random-search]\nruns: 30\nbudget: 10000\nseed: 11\n");
    const std::string reference = dir.file("reference"), killed = dir.file("killed");
    REQUIRE(waitExit(spawnJunction({"study", file, "--output", reference, "--jobs", "1"})) == 0);
    const auto expected = canonicalRecords(resultsFilePath(reference));
    REQUIRE(expected.size() == 90);

    const std::string mark = "kill-" + std::to_string(::getpid());
    const pid_t mpirun = spawnMpiStudy(3, file, killed, 1, mark);
    bool killedRank = false;
    pid_t rank = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!killedRank && std::chrono::steady_clock::now() < deadline)
    {
        // The rank is found once, before the records grow: a scan of /proc takes long on a loaded
        // machine, and the whole study takes about half a second.
        if (rank == 0)
            rank = findRank(mark, 1);
        if (rank != 0 && fileLines(resultsFilePath(killed)).size() >= 10)
            killedRank = ::kill(rank, SIGKILL) == 0;
        int status = 0;
        if (!killedRank && ::waitpid(mpirun, &status, WNOHANG) == mpirun)
            FAIL("the MPI study finished before a rank could be killed");
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    REQUIRE(killedRank);
    CHECK(waitExit(mpirun) != 0); // mpirun ends the job when a rank dies
    const std::size_t saved = fileLines(resultsFilePath(killed)).size();
    CHECK(saved < 90);

    REQUIRE(waitExit(spawnMpiStudy(3, file, killed, 1, mark + "-rerun")) == 0);
    CHECK(fileLines(resultsFilePath(killed)).size() == 90);
    CHECK(canonicalRecords(resultsFilePath(killed)) == expected);
}
