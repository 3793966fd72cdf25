// `junction study` then `junction report` through the binary, as a user runs them.
#include "StudyTesting.h"
#include "junction/framework/AtomicFile.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>

using namespace junction;
using namespace junction::test;

namespace
{
    const std::string kJunction = std::string(JUNCTION_BINARY_DIR) + "/cli/junction";

    /** Runs junction in folder, as a user would with relative paths. */
    int run(const std::string &folder, const std::string &arguments)
    {
        const int status =
            std::system(("cd '" + folder + "' && " + kJunction + " " + arguments + " > /dev/null 2>&1").c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
} // namespace

TEST_CASE("junction report writes the tables and the SVG figures of a study", "[studies][report]")
{
    ScratchDir dir("report");
    const std::string study = dir.file("study.yaml");
    // The same optimizer under two labels must tie everywhere; random search against RADES on the
    // sphere is separated in every run (exact p = 2 / C(20,10)).
    writeFileAtomically(study, "name: demo\ndescription: report test\n"
                               "problems: ['sphere:dim=5', 'rastrigin:dim=3']\n"
                               "optimizers: [{label: RADES, name: rades}, random-search, "
                               "{label: twin, spec: random-search}]\nruns: 10\nbudget: 400\nseed: 3\n");
    const std::string here = dir.path().string();
    REQUIRE(run(here, "study study.yaml --output results") == 0);
    REQUIRE(run(here, "report results --out report") == 0);

    const std::string md = readFile(dir.file("report/report.md"));
    CHECK(contains(md, "# Study report: demo"));
    CHECK(contains(md, "| records | 60 of 60 |"));
    CHECK(contains(md, "`rades:NP=10,F=0.7,CR=0.5,accept=better,repair=midpoint,Q=128,beta=2"));
    CHECK(contains(md, "**Sign convention:** the row optimizer against the column optimizer"));
    CHECK(contains(md, "| 1 | RADES | 4 | 0 | 0 | 4 |"));
    CHECK(contains(md, "| RADES | · | + | + |"));
    CHECK(contains(md, "| random-search | − | · | = |"));
    CHECK(contains(md, "| twin | − | = | · |"));
    CHECK(contains(md, "**Friedman test** over 2 problems"));
    CHECK(contains(md, "Made with `junction report results --out report`"));
    CHECK_FALSE(contains(md, here)); // nothing of this machine but what the command line gave
    for (const char *figure : {"win-tie-loss", "pairwise", "convergence-1", "convergence-2"})
    {
        const std::string svg = readFile(dir.file(std::string("report/figures/") + figure + ".svg"));
        CHECK(contains(svg, "<svg"));
        CHECK(contains(md, std::string("figures/") + figure + ".svg"));
        CHECK(std::filesystem::exists(dir.file(std::string("report/charts/") + figure + ".gp")));
    }
    CHECK(contains(readFile(dir.file("report/figures/convergence-1.svg")), "RADES"));

    // A report of an unfinished study says so: let the manifest ask for 12 runs.
    std::string manifest = readFile(dir.file("results/study.json"));
    manifest.replace(manifest.find("\"runs\": 10"), 10, "\"runs\": 12");
    writeFileAtomically(dir.file("results/study.json"), manifest);
    REQUIRE(run(here, "report results --out report2") == 0);
    const std::string partial = readFile(dir.file("report2/report.md"));
    CHECK(contains(partial, "**Incomplete study:** 6 cells have fewer runs"));
    CHECK(contains(partial, "sphere:dim=5 / RADES: 10 of 12 runs"));

    CHECK(run(here, "report nowhere") != 0);
}
