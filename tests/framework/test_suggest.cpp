#include "junction/framework/Params.h"
#include "junction/framework/Suggest.h"

#include <catch2/catch.hpp>

using namespace junction;

TEST_CASE("did you mean: typos, swaps and case are close, other words are not", "[suggest]")
{
    const std::vector<std::string> commands{"list", "optimize", "solve", "study", "report", "compare"};
    CHECK(closestMatch("slove", commands) == "solve"); // two letters swapped
    CHECK(closestMatch("optimise", commands) == "optimize");
    CHECK(closestMatch("Study", commands) == "study");
    CHECK(closestMatch("xyz", commands).empty());
    CHECK(closestMatch("lenght", {"id", "length", "width"}) == "length");
    CHECK(didYouMean("--seeed", {"--seed", "--fes"}) == "; did you mean '--seed'?");
    CHECK(didYouMean("banana", {"--seed"}).empty());
}

TEST_CASE("a name-or-path parameter takes any non-empty text and lists its known names", "[params]")
{
    ParamSet p("lattice");
    p.declareNameOrPath("scenario", "paper-1", {"paper-1", "paper-2"}, "scenario");
    CHECK(p.text("scenario") == "paper-1");
    p.set("scenario", "../my/own.yaml");
    CHECK(p.text("scenario") == "../my/own.yaml");
    CHECK_THROWS_WITH(p.set("scenario", ""), Catch::Contains("a file path or one of paper-1|paper-2"));
    CHECK_THROWS_WITH(p.set("scenaro", "x"), Catch::Contains("did you mean 'scenario'?"));
}
