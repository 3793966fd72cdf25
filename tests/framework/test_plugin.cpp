#include "junction/framework/Plugin.h"
#include "junction/optimizers/Builtins.h"

#include <catch2/catch.hpp>

using namespace junction;

namespace
{
    struct Registries
    {
        Registry<Optimizer> optimizers{"optimizer"};
        Registry<Problem> problems{"problem"};
        Registries()
        {
            registerBuiltinOptimizers(optimizers);
        }
        PluginRegistries view()
        {
            return {optimizers, problems};
        }
    };

    class Square : public Problem
    {
    public:
        std::string name() const override
        {
            return "square";
        }
        const Bounds &bounds() const override
        {
            return bounds_;
        }
        Evaluation evaluate(std::span<const double> x) const override
        {
            return {x[0] * x[0], true, {}};
        }

    private:
        Bounds bounds_{{-1.0}, {3.0}};
    };

    std::string loadError(const std::string &path, Registries &r)
    {
        try
        {
            loadPlugin(path, r.view());
        }
        catch (const PluginError &e)
        {
            return e.what();
        }
        return "";
    }
} // namespace

TEST_CASE("a plugin registers optimizers that run and keep their library loaded", "[plugin]")
{
    std::shared_ptr<Optimizer> optimizer;
    {
        Registries r;
        loadPlugin(TEST_PLUGIN_GOOD, r.view());
        REQUIRE(r.optimizers.contains("test.centre"));
        optimizer = r.optimizers.create("test.centre:repeats=3");
    } // the registry, and its handle on the library, are gone; the object keeps the library open
    Square problem;
    ObservedProblem observed(problem, 10);
    Rng rng(1);
    const OptimizationResult result = optimizer->minimize(observed, rng);
    CHECK(result.evaluations == 3);
    CHECK(result.x == std::vector<double>{1.0});
    CHECK(optimizer->name() == "test.centre");
}

TEST_CASE("plugin failures are clear errors and change nothing", "[plugin]")
{
    Registries r;
    const std::string before = r.optimizers.names();

    CHECK(loadError("/nonexistent/plugin.so", r) == "plugin '/nonexistent/plugin.so': no such file");
    CHECK(loadError(TEST_PLUGIN_ABI, r)
              .find("was built for plugin ABI " + std::to_string(kPluginAbiVersion + 41) +
                    " but this Junction has ABI " + std::to_string(kPluginAbiVersion)) != std::string::npos);
    CHECK(loadError(TEST_PLUGIN_THROWS, r).find("registration failed: the plugin's configuration is broken") !=
          std::string::npos);
    CHECK(loadError(TEST_PLUGIN_DUPLICATE, r).find("optimizer 'random-search' is already registered") !=
          std::string::npos);
    CHECK(loadError(TEST_PLUGIN_NOENTRY, r).find("no entry point 'junction_plugin_register'") != std::string::npos);
    CHECK(loadError(JUNCTION_SOURCE_DIR "/CMakeLists.txt", r).find("cannot load") != std::string::npos);

    CHECK(r.optimizers.names() == before); // nothing half-registered
}

TEST_CASE("a registry holding plugin entries unloads the library only after its entries", "[plugin]")
{
    for (int k = 0; k < 3; ++k) // each round loads, uses and destroys; a wrong order crashes here
    {
        Registries r;
        loadPlugin(TEST_PLUGIN_GOOD, r.view());
        CHECK(r.optimizers.parameters("test.centre").integer("repeats") == 1);
    }
}
