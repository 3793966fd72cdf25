// The readers refuse out-of-range numbers with the file, line and field, never with undefined
// behaviour or a library's bare message (issue 15, repro 4).
#include "junction/framework/study/Results.h"
#include "junction/framework/study/Study.h"
#include "junction/planners/scenario/Solution.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

using namespace junction;
using Catch::Contains;

namespace
{
    std::string recordError(const std::string &line)
    {
        try
        {
            recordFromJson(line, "results.jsonl:7");
        }
        catch (const ResultsError &e)
        {
            return e.what();
        }
        return "";
    }

    const std::string tail = R"(,"seed":1,"problem_seed":1,"budget":1,"evaluations":1,"best_cost":1,"feasible":true,)"
                             R"("best_x":[0],"wall_time":0,"metrics":{},"trace":[[1,1]]})";
} // namespace

TEST_CASE("reader robustness: a run number beyond 64 bits is refused, not cast", "[studies][results]")
{
    const std::string error =
        recordError(R"({"problem":"","optimizer":"","spec":"","run":53097832017168968942)" + tail);
    CHECK_THAT(error, Contains("results.jsonl:7: field 'run': expected a whole number in [0, "));
    CHECK_THAT(recordError(R"({"problem":"","optimizer":"","spec":"","run":2.5)" + tail), Contains("field 'run'"));
    CHECK_THAT(recordError(R"({"problem":"","optimizer":"","spec":"","run":-3)" + tail), Contains("field 'run'"));
    CHECK(recordError(R"({"problem":"","optimizer":"","spec":"","run":3)" + tail).empty());
}

TEST_CASE("reader robustness: a number beyond a double names the file and line, without nlohmann's prefix",
          "[studies][results]")
{
    const std::string error = recordError(R"({"problem":"","optimizer":"","spec":"","run":1e400)" + tail);
    CHECK_THAT(error, Contains("results.jsonl:7: not a JSON record: number overflow"));
    CHECK_THAT(error, !Contains("[json.exception"));

    const std::string path = (std::filesystem::temp_directory_path() / "junction-overflow-solution.json").string();
    std::ofstream(path) << R"({"feasible": true, "cost": 1e400})";
    try
    {
        planners::readSolution(path);
        FAIL("loaded");
    }
    catch (const std::exception &e)
    {
        CHECK_THAT(e.what(), Contains(path + ": not valid JSON: number overflow") && !Contains("[json.exception"));
    }
}

TEST_CASE("reader robustness: a list as a parameter name in a study file is refused with the file and line",
          "[studies][file]")
{
    try
    {
        parseStudy("problems: [sphere]\noptimizers:\n  - {name: rades, [F]: 1}\n", "s.yaml", {});
        FAIL("parsed");
    }
    catch (const std::exception &e)
    {
        CHECK_THAT(e.what(), Contains("s.yaml") && Contains("line 3") && Contains("parameter name"));
        CHECK_THAT(e.what(), !Contains("bad conversion"));
    }
}
