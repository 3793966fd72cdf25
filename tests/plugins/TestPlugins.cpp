// Plugins for the loader tests, one per TEST_PLUGIN_KIND: a working one, one built for another ABI,
// one whose registration throws, one that takes a built-in name, one without the entry point; and for
// the reliability tests an optimizer that evaluates nothing, optimizers that segfault or abort, and
// a plugin that segfaults while it registers, and an optimizer that throws.

#include <csignal>
#include <cstdlib>
#include <junction/framework/Plugin.h>
#include <stdexcept>

namespace
{
    /** Evaluates the box centre once: enough to tell that plugin code ran. */
    class CentreProbe : public junction::Optimizer
    {
    public:
        static junction::ParamSet parameters()
        {
            junction::ParamSet p;
            p.declareInteger("repeats", 1, 1, 100, "how many times to evaluate the centre");
            return p;
        }
        explicit CentreProbe(const junction::ParamSet &params)
          : Optimizer(params)
          , repeats_(static_cast<int>(params.integer("repeats")))
        {
        }
        bool isStochastic() const override
        {
            return false;
        }

    protected:
        void search(junction::ObservedProblem &problem, junction::Rng &) const override
        {
            std::vector<double> x(problem.dimension());
            for (std::size_t j = 0; j < x.size(); ++j)
                x[j] = 0.5 * (problem.bounds().lower[j] + problem.bounds().upper[j]);
            for (int k = 0; k < repeats_; ++k)
                problem.evaluate(x);
        }

    private:
        int repeats_;
    };

    /** Returns without evaluating (kind 5), dies in its search: SIGSEGV (6) or abort (7), or throws (9). */
    template <int Kind> class Misbehaving : public junction::Optimizer
    {
    public:
        static junction::ParamSet parameters()
        {
            return junction::ParamSet();
        }
        explicit Misbehaving(const junction::ParamSet &params)
          : Optimizer(params)
        {
        }
        bool isStochastic() const override
        {
            return false;
        }

    protected:
        void search(junction::ObservedProblem &, junction::Rng &) const override
        {
            if constexpr (Kind == 6)
                std::raise(SIGSEGV);
            else if constexpr (Kind == 7)
                std::abort();
            else if constexpr (Kind == 9)
                throw std::runtime_error("bad.throw: the search failed on purpose");
        }
    };
} // namespace

#if TEST_PLUGIN_KIND == 0
JUNCTION_PLUGIN(registries)
{
    registries.optimizers.add<CentreProbe>("test.centre", "evaluates the box centre");
}
#elif TEST_PLUGIN_KIND == 1
extern "C" __attribute__((visibility("default"))) void junction_plugin_register(junction::PluginRegistries *, int,
                                                                                junction::PluginStatus *status)
{
    status->pluginAbi = junction::kPluginAbiVersion + 41;
    status->code = junction::PluginStatus::AbiMismatch;
}
#elif TEST_PLUGIN_KIND == 2
JUNCTION_PLUGIN(registries)
{
    registries.optimizers.add<CentreProbe>("test.half-registered", "registered before the failure");
    throw std::runtime_error("the plugin's configuration is broken");
}
#elif TEST_PLUGIN_KIND == 3
JUNCTION_PLUGIN(registries)
{
    registries.optimizers.add<CentreProbe>("test.fine", "a new name");
    registries.optimizers.add<CentreProbe>("random-search", "a name the host already has");
}
#elif TEST_PLUGIN_KIND == 5
JUNCTION_PLUGIN(registries)
{
    registries.optimizers.add<Misbehaving<5>>("test.zero", "returns without evaluating");
}
#elif TEST_PLUGIN_KIND == 6
JUNCTION_PLUGIN(registries)
{
    registries.optimizers.add<Misbehaving<6>>("bad.segv", "segfaults in its search");
}
#elif TEST_PLUGIN_KIND == 7
JUNCTION_PLUGIN(registries)
{
    registries.optimizers.add<Misbehaving<7>>("bad.abort", "aborts in its search");
}
#elif TEST_PLUGIN_KIND == 8
JUNCTION_PLUGIN(registries)
{
    (void)registries;
    std::raise(SIGSEGV); // dies while the host loads it
}
#elif TEST_PLUGIN_KIND == 9
JUNCTION_PLUGIN(registries)
{
    registries.optimizers.add<Misbehaving<9>>("bad.throw", "throws in its search");
}
#elif TEST_PLUGIN_KIND == 4
// A shared library without the entry point.
extern "C" __attribute__((visibility("default"))) int not_a_junction_plugin()
{
    return 0;
}
#endif
