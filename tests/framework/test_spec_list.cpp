#include "junction/framework/Params.h"
#include "junction/framework/Spec.h"

#include <catch2/catch.hpp>

using namespace junction;
using Specs = std::vector<std::string>;

TEST_CASE("a spec list splits at the commas between specs, not inside their parameters", "[spec]")
{
    CHECK(splitSpecList("a,b:k=v,k2=v2,c") == Specs{"a", "b:k=v,k2=v2", "c"});
    CHECK(splitSpecList("rades") == Specs{"rades"});
    CHECK(splitSpecList("") == Specs{});
    CHECK(splitSpecList("RRTstar:range=5,goal_bias=0.1, RRTConnect,OptimizerPlanner:optimizer=rades,fes=10") ==
          Specs{"RRTstar:range=5,goal_bias=0.1", "RRTConnect", "OptimizerPlanner:optimizer=rades,fes=10"});
    CHECK(splitSpecList(" nlopt.bobyqa:restarts=false , derand ") == Specs{"nlopt.bobyqa:restarts=false", "derand"});
    // Every piece is a spec parseSpec accepts, with the parameters it was given.
    const Spec b = parseSpec(splitSpecList("a,b:k=v,k2=v2,c")[1]);
    CHECK(b.name == "b");
    CHECK(b.params == ParamValues{{"k", "v"}, {"k2", "v2"}});
}

TEST_CASE("a spec list with an empty entry or a parameter of no spec is refused", "[spec]")
{
    CHECK_THROWS_AS(splitSpecList("a,,b"), ParamError);
    CHECK_THROWS_WITH(splitSpecList("a,"), Catch::Contains("empty entry"));
    CHECK_THROWS_WITH(splitSpecList("k=v,a"), Catch::Contains("'k=v' is a parameter with no 'name:' before it"));
    CHECK_THROWS_AS(splitSpecList("a,k=v"), ParamError); // 'a' takes no parameters: "a:k=v" was meant
}
