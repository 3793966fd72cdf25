// `junction bench-eval` with --problem given more than once: the problems take turns on each
// scenario, every row names its problem and gives its CPU ratio to the first one's.
#include "CommandRunner.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

using junction::test::runJunction;
using junction::test::scratchFolder;
using junction::test::slurp;

TEST_CASE("bench-eval: several problems take turns, each row with its ratio to the first", "[cli][bench-eval]")
{
    const std::string dir = scratchFolder("bench-eval-problems");
    const auto r = runJunction("bench-eval --scenario paper-1 --scenario paper-2 --evaluations 3 --problem "
                               "objective=length --problem objective=delay --json " +
                               dir + "/t.json");
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.out, Catch::Contains("ratio"));
    CHECK_THAT(r.out, Catch::Contains("objective=delay"));
    const auto j = nlohmann::json::parse(slurp(dir + "/t.json"));
    CHECK(j["problems"] == nlohmann::json::array({"objective=length", "objective=delay"}));
    REQUIRE(j["rows"].size() == 4);
    for (std::size_t k = 0; k < 4; ++k)
    {
        const auto &row = j["rows"][k];
        CHECK(row["scenario"] == (k < 2 ? "paper-1" : "paper-2"));
        CHECK(row["problem"] == (k % 2 == 0 ? "objective=length" : "objective=delay"));
        CHECK(row["evaluations"] == 3);
        CHECK(row["feasible"] == 3);
        CHECK(row["median_cpu_ms"].get<double>() > 0.0);
        const auto &first = j["rows"][k - k % 2];
        CHECK(row["cpu_ratio_to_first"].get<double>() ==
              Approx(row["median_cpu_ms"].get<double>() / first["median_cpu_ms"].get<double>()));
    }
    CHECK(j["rows"][0]["cpu_ratio_to_first"] == 1.0);

    // One problem (or none): the table of before, without problem and ratio columns.
    const auto one = runJunction("bench-eval --scenario paper-1 --evaluations 2 --json " + dir + "/one.json");
    REQUIRE(one.exitCode == 0);
    CHECK_THAT(one.out, !Catch::Contains("ratio"));
    const auto k = nlohmann::json::parse(slurp(dir + "/one.json"));
    CHECK(k["problems"] == nlohmann::json::array({""}));
    CHECK_FALSE(k["rows"][0].contains("cpu_ratio_to_first"));

    // Every --problem is checked before any work.
    const auto twice =
        runJunction("bench-eval --scenario paper-1 --problem objective=delay --problem scenario=paper-3");
    CHECK(twice.exitCode == 2);
    CHECK_THAT(twice.err, Catch::Contains("give it once"));
    CHECK(twice.out.empty());
    const auto bad = runJunction("bench-eval --scenario paper-1 --problem objective=delay --problem objective=bogus");
    CHECK(bad.exitCode == 1);
    CHECK_THAT(bad.err, Catch::Contains("objective") && Catch::Contains("delay|weighted"));
    CHECK(bad.out.empty()); // every problem is made before the table starts
}
