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

TEST_CASE("spec values may be quoted: a path with ',' or ':' stays one value", "[spec]")
{
    const Spec s = parseSpec("lattice:scenario=\"my dir/a,b.yaml\",iterations=500");
    CHECK(s.name == "lattice");
    CHECK(s.params == ParamValues{{"scenario", "my dir/a,b.yaml"}, {"iterations", "500"}});
    CHECK(parseSpec("lattice:scenario='x:y.yaml'").params == ParamValues{{"scenario", "x:y.yaml"}});
    CHECK(parseSpec("lattice:scenario=/abs/path/file.yaml").params == ParamValues{{"scenario", "/abs/path/file.yaml"}});
    // toString quotes what needs it, so that the text parses back to the same spec.
    CHECK(toString(s) == "lattice:scenario=\"my dir/a,b.yaml\",iterations=500");
    CHECK(parseSpec(toString(s)).params == s.params);
    CHECK(splitSpecList("lattice:scenario=\"a,b.yaml\",iterations=5,rades") ==
          Specs{"lattice:scenario=\"a,b.yaml\",iterations=5", "rades"});
    // A continuation whose value holds ':' (a path) still continues the spec before it.
    CHECK(splitSpecList("lattice:iterations=5,scenario=C:/x.yaml") == Specs{"lattice:iterations=5,scenario=C:/x.yaml"});
    CHECK_THROWS_WITH(parseSpec("lattice:scenario=\"open"), Catch::Contains("unclosed quote"));
}
