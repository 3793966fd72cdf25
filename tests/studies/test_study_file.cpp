#include "StudyTesting.h"
#include "junction/framework/study/Study.h"
#include "junction/optimizers/Builtins.h"
#include "junction/problems/Builtins.h"

#include <catch2/catch.hpp>

using namespace junction;

namespace
{
    std::vector<std::string> testSuite(const std::string &suite)
    {
        if (suite == "analytic")
            return {"sphere:dim=2", "rosenbrock:dim=2"};
        throw StudyError("unknown suite '" + suite + "'");
    }

    StudyDefinition parse(const std::string &text)
    {
        return parseStudy(text, "s.yaml", testSuite);
    }

    std::string errorOf(const std::string &text)
    {
        try
        {
            parse(text);
        }
        catch (const StudyError &e)
        {
            return e.what();
        }
        return "no error";
    }
} // namespace

TEST_CASE("a study file gives problems, labelled optimizers, runs, budget, seed and output", "[studies][file]")
{
    const auto s = parse(R"(name: demo
description: two problems
problems: [sphere:dim=3, {name: rosenbrock, dim: 4}]
optimizers:
  - random-search
  - {label: RS-two, spec: random-search}
  - {name: nlopt.crs2-lm, population: 20, label: CRS}
runs: 7
budget: 300
seed: 42
output: out/demo
)");
    CHECK(s.name == "demo");
    CHECK(s.description == "two problems");
    REQUIRE(s.problems.size() == 2);
    CHECK(s.problems[0].key == "sphere:dim=3");
    CHECK(s.problems[1].key == "rosenbrock:dim=4");
    CHECK(s.problems[1].where == "s.yaml:3");
    REQUIRE(s.optimizers.size() == 3);
    CHECK(s.optimizers[0].label == "random-search");
    CHECK(s.optimizers[1].label == "RS-two");
    CHECK(toString(s.optimizers[1].spec) == "random-search");
    CHECK(s.optimizers[2].label == "CRS");
    CHECK(toString(s.optimizers[2].spec) == "nlopt.crs2-lm:population=20");
    CHECK(s.optimizers[2].where == "s.yaml:7");
    CHECK(s.runs == 7);
    CHECK(s.budget == 300);
    CHECK(s.seed == 42);
    CHECK(s.output == "out/demo");
}

TEST_CASE("defaults: name from the file, seed 1, output results/<name>, labels from specs", "[studies][file]")
{
    const auto s = parseStudy("problems: [sphere]\noptimizers: [random-search]\nruns: 1\nbudget: 5\n",
                              "dir/my-study.yaml", testSuite);
    CHECK(s.name == "my-study");
    CHECK(s.seed == 1);
    CHECK(s.output == "results/my-study");
    CHECK(s.optimizers[0].label == "random-search");
    // The same name twice gets the same label: an error that asks for labels.
    CHECK_THROWS_WITH(parseStudy("problems: [sphere]\noptimizers: [random-search, random-search]\nruns: 1\nbudget: 5\n",
                                 "t.yaml", testSuite),
                      Catch::Contains("label 'random-search' is used twice"));
    // Two specs of one name are labelled by their whole spec.
    const auto two = parse("problems: [sphere]\noptimizers: ['nlopt.esch:population=5', 'nlopt.esch:population=9']\n"
                           "runs: 1\nbudget: 5\n");
    CHECK(two.optimizers[0].label == "nlopt.esch:population=5");
    CHECK(two.optimizers[1].label == "nlopt.esch:population=9");
}

TEST_CASE("a suite expands through the resolver, before the listed problems", "[studies][file]")
{
    const auto s = parse("suite: analytic\nproblems: [ackley]\noptimizers: [random-search]\nruns: 2\nbudget: 10\n");
    REQUIRE(s.problems.size() == 3);
    CHECK(s.problems[0].key == "sphere:dim=2");
    CHECK(s.problems[1].key == "rosenbrock:dim=2");
    CHECK(s.problems[0].where == "s.yaml:1");
    CHECK(s.problems[2].key == "ackley");
    CHECK_THAT(errorOf("suite: nope\noptimizers: [random-search]\nruns: 2\nbudget: 10\n"),
               Catch::Contains("s.yaml:1: field 'suite': unknown suite 'nope'"));
}

TEST_CASE("study file errors name the file, the line and the field", "[studies][file]")
{
    const std::string base = "problems: [sphere]\noptimizers: [random-search]\n";
    CHECK_THAT(errorOf(base + "runs: 0\nbudget: 10\n"),
               Catch::Contains("s.yaml:3: field 'runs': expected an integer >= 1, got '0'"));
    CHECK_THAT(errorOf(base + "runs: 2\nbudget: many\n"),
               Catch::Contains("s.yaml:4: field 'budget': expected an integer >= 1, got 'many'"));
    CHECK_THAT(errorOf(base + "runs: -3\nbudget: 10\n"), Catch::Contains("field 'runs'"));
    CHECK_THAT(errorOf(base + "runs: 2\nbudget: 10\nbudgte: 4\n"),
               Catch::Contains("s.yaml:5: unknown field 'budgte'; expected one of"));
    CHECK_THAT(errorOf(base + "budget: 10\n"), Catch::Contains("s.yaml: field 'runs' is missing"));
    CHECK_THAT(errorOf("problems: [sphere]\nruns: 2\nbudget: 10\n"), Catch::Contains("field 'optimizers' is missing"));
    CHECK_THAT(errorOf("optimizers: [random-search]\nruns: 2\nbudget: 10\n"),
               Catch::Contains("field 'problems': the study needs at least one problem"));
    CHECK_THAT(errorOf("problems: [sphere, sphere]\noptimizers: [random-search]\nruns: 2\nbudget: 10\n"),
               Catch::Contains("s.yaml:1: field 'problems': 'sphere' is listed twice"));
    CHECK_THAT(errorOf("problems: [sphere]\noptimizers:\n  - {name: rades, F: [1, 2]}\nruns: 2\nbudget: 10\n"),
               Catch::Contains("s.yaml:3"));
    CHECK_THAT(errorOf("problems: [sphere\n"), Catch::Contains("s.yaml:2: not valid YAML"));
    CHECK_THAT(errorOf("- a\n- b\n"), Catch::Contains("s.yaml: a study file must be a map"));
    CHECK_THROWS_WITH(loadStudy("/nonexistent/study.yaml", testSuite), Catch::Contains("/nonexistent/study.yaml"));
}

TEST_CASE("validation reports unknown names and bad parameters at their entry", "[studies][file]")
{
    Registry<Problem> problems("problem");
    Registry<Optimizer> optimizers("optimizer");
    registerBuiltinProblems(problems);
    registerBuiltinOptimizers(optimizers);
    const auto bad = parse("problems: [sphere, 'sphere:dim=0']\noptimizers: [random-search]\nruns: 1\nbudget: 5\n");
    CHECK_THROWS_WITH(validateStudy(bad, problems, optimizers), Catch::Contains("s.yaml:1: problem 'sphere:dim=0'"));
    const auto unknown = parse("problems: [sphere]\noptimizers:\n  - random-search\n  - no-such-optimizer\n"
                               "runs: 1\nbudget: 5\n");
    CHECK_THROWS_WITH(validateStudy(unknown, problems, optimizers),
                      Catch::Contains("s.yaml:4: optimizer 'no-such-optimizer': unknown optimizer"));
    Registry<Problem> probeProblems("problem");
    Registry<Optimizer> probeOptimizers("optimizer");
    test::registerProbes(probeProblems, probeOptimizers);
    CHECK(canonicalSpec(probeOptimizers, parseSpec("probe-search:stop_after=5")) ==
          "probe-search:shrink=1,stop_after=5");
    CHECK(canonicalSpec(probeOptimizers, parseSpec("probe-search")) == "probe-search:shrink=1,stop_after=0");
}

TEST_CASE("cells are run-major and their seeds depend only on the cell", "[studies][file]")
{
    const auto s = parse("problems: [sphere, ackley]\noptimizers: [random-search, {label: b, spec: 'nlopt.esch'}]\n"
                         "runs: 3\nbudget: 5\nseed: 9\n");
    const auto cells = studyCells(s);
    REQUIRE(cells.size() == 12);
    CHECK(cells[0].run == 0);
    CHECK(cells[3].run == 0);
    CHECK(cells[4].run == 1);
    CHECK(cells[0].seed != cells[1].seed);
    CHECK(cells[0].problemSeed == cells[1].problemSeed); // common to the optimizers of a problem and run
    CHECK(cells[0].problemSeed != cells[2].problemSeed);
    // Reordering the study file does not change a cell's seeds.
    const auto swapped = parse("problems: [ackley, sphere]\noptimizers: [{label: b, spec: 'nlopt.esch'}, "
                               "random-search]\nruns: 3\nbudget: 5\nseed: 9\n");
    const auto swappedCells = studyCells(swapped);
    CHECK(swappedCells[3].seed == cells[0].seed); // sphere x random-search, run 0
    CHECK(swappedCells[3].problemSeed == cells[0].problemSeed);
    const auto otherSeed = parse("problems: [sphere, ackley]\noptimizers: [random-search, {label: b, spec: "
                                 "'nlopt.esch'}]\nruns: 3\nbudget: 5\nseed: 10\n");
    CHECK(studyCells(otherSeed)[0].seed != cells[0].seed);
}
