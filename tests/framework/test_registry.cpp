#include "junction/framework/Registry.h"
#include "junction/optimizers/Builtins.h"

#include <catch2/catch.hpp>

using namespace junction;

namespace
{
    class Shape
    {
    public:
        explicit Shape(const ParamSet &params)
          : params_(params)
        {
        }
        virtual ~Shape() = default;
        static ParamSet parameters()
        {
            ParamSet p;
            p.declareInteger("sides", 3, 3, 12, "number of sides");
            p.declareReal("size", 1.0, 0.0, 10.0, "edge length");
            return p;
        }
        const ParamSet &params() const
        {
            return params_;
        }

    private:
        ParamSet params_;
    };
} // namespace

TEST_CASE("create applies preset then user parameters and names the object", "[registry]")
{
    Registry<Shape> registry("shape");
    registry.add<Shape>("triangle", "three sides");
    registry.add<Shape>("square", "four sides", {{"sides", "4"}});
    auto square = registry.create("square:size=2");
    CHECK(square->params().owner() == "square");
    CHECK(square->params().integer("sides") == 4);
    CHECK(square->params().real("size") == 2.0);
    CHECK(registry.create("square:sides=5")->params().integer("sides") == 5);
    CHECK(registry.parameters("square").integer("sides") == 4);
    CHECK(registry.names() == "square, triangle");
}

TEST_CASE("registry errors say what is known or allowed", "[registry]")
{
    Registry<Shape> registry("shape");
    registry.add<Shape>("triangle", "three sides");
    CHECK_THROWS_WITH(registry.add<Shape>("triangle", "again"), "shape 'triangle' is already registered");
    CHECK_THROWS_WITH(registry.create("circle"), "unknown shape 'circle'; known: triangle");
    CHECK_THROWS_WITH(registry.create("triangle:sides=2"),
                      "triangle: parameter sides='2' is invalid; expected an integer in [3, 12]");
    CHECK_THROWS_WITH(registry.create("triangle:colour=red"),
                      "triangle: unknown parameter 'colour'; allowed: sides, size");
    CHECK_THROWS_AS(registry.add<Shape>("bad", "preset out of range", {{"sides", "40"}}), ParamError);
    CHECK_FALSE(registry.contains("bad"));
}

TEST_CASE("merge is all or nothing", "[registry]")
{
    Registry<Shape> a("shape"), b("shape");
    a.add<Shape>("triangle", "");
    b.add<Shape>("square", "");
    b.add<Shape>("triangle", "");
    CHECK_THROWS_AS(a.merge(std::move(b)), RegistryError);
    CHECK_FALSE(a.contains("square"));
}

TEST_CASE("the listing shows names, descriptions and, verbosely, parameters", "[registry]")
{
    Registry<Shape> registry("shape");
    registry.add<Shape>("triangle", "three sides");
    registry.add<Shape>("square", "four sides", {{"sides", "4"}});
    CHECK(listing(registry, false) == "  square    four sides\n  triangle  three sides\n");
    const std::string verbose = listing(registry, true);
    CHECK(verbose.find("sides=4  (an integer in [3, 12]) number of sides") != std::string::npos);
}

TEST_CASE("built-in optimizers are registered explicitly and include random search", "[registry]")
{
    Registry<Optimizer> registry("optimizer");
    registerBuiltinOptimizers(registry);
    REQUIRE(registry.contains("random-search"));
    for (const auto *entry : registry.entries())
        CHECK_FALSE(entry->description.empty());
}
