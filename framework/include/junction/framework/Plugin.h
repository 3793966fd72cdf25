#pragma once
// Plugins: a shared library exporting one registration entry point, for optimizers, problems and
// the registries of higher layers (planners) alike.
//
// A plugin source does:
//     #include <junction/framework/Plugin.h>
//     JUNCTION_PLUGIN(registries) { registries.optimizers.add<MyOptimizer>("my-opt", "what it does"); }
// and for a registry the host offers from a higher layer (e.g. the planners'):
//     JUNCTION_PLUGIN(registries) { registries.get<junction::planners::PlannerFactory>().add(...); }

#include "junction/framework/Optimizer.h"
#include "junction/framework/Problem.h"
#include "junction/framework/Registry.h"

#include <functional>
#include <memory>
#include <string>
#include <typeindex>
#include <vector>

namespace junction
{
    /** Bumped whenever a change to Registry, Optimizer, Problem, ParamSet or ObservedProblem
        breaks binary compatibility with plugins built earlier. */
    inline constexpr int kPluginAbiVersion = 2;

    class PluginError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /** The registries a plugin adds to: the framework's two, and those a host offers from the layers
        above the framework (the framework cannot name their types). */
    class PluginRegistries
    {
    public:
        PluginRegistries(Registry<Optimizer> &optimizers, Registry<Problem> &problems)
          : optimizers(optimizers)
          , problems(problems)
        {
        }

        Registry<Optimizer> &optimizers;
        Registry<Problem> &problems;

        /** Host side: lets plugins add to `registry`. */
        template <class T> void offer(Registry<T> &registry)
        {
            offers_.push_back(
                {std::type_index(typeid(T)), &registry,
                 [](void *target) -> std::shared_ptr<void>
                 { return std::make_shared<Registry<T>>(static_cast<Registry<T> *>(target)->kind()); },
                 [](void *staging, std::shared_ptr<void> library)
                 { static_cast<Registry<T> *>(staging)->setLibrary(std::move(library)); },
                 [](void *target, void *staging)
                 {
                     auto &to = *static_cast<Registry<T> *>(target);
                     for (const auto *e : static_cast<Registry<T> *>(staging)->entries())
                         if (to.contains(e->name))
                             throw RegistryError(to.kind() + " '" + e->name + "' is already registered");
                 },
                 [](void *target, void *staging)
                 { static_cast<Registry<T> *>(target)->merge(std::move(*static_cast<Registry<T> *>(staging))); }});
        }

        /** Plugin side: the offered registry of T; PluginError when the host offers none. */
        template <class T> Registry<T> &get() const
        {
            for (const Offer &o : offers_)
                if (o.type == std::type_index(typeid(T)))
                    return *static_cast<Registry<T> *>(o.registry);
            throw PluginError(std::string("this host offers no registry of ") + typeid(T).name());
        }

        /** A registry offered by the host, type-erased for loadPlugin's staging. */
        struct Offer
        {
            std::type_index type;
            void *registry;
            std::function<std::shared_ptr<void>(void *target)> stage;
            std::function<void(void *staging, std::shared_ptr<void> library)> setLibrary;
            std::function<void(void *target, void *staging)> checkMerge; // throws RegistryError on a clash
            std::function<void(void *target, void *staging)> merge;
        };
        const std::vector<Offer> &offers() const
        {
            return offers_;
        }
        void addOffer(Offer offer)
        {
            offers_.push_back(std::move(offer));
        }

    private:
        std::vector<Offer> offers_;
    };

    /** What the entry point reports back; error is set when status != Ok. */
    struct PluginStatus
    {
        enum Code
        {
            Ok = 0,
            AbiMismatch = 1,
            Failed = 2
        };
        int code = Ok;
        int pluginAbi = kPluginAbiVersion;
        std::string error;
    };

    /** Opens the library, checks its ABI version and adds what it registers to the registries.
        Failures (unreadable file, missing entry point, ABI mismatch, a throwing plugin, a name
        already taken) throw PluginError and leave the registries unchanged. */
    void loadPlugin(const std::string &path, const PluginRegistries &registries);
} // namespace junction

#define JUNCTION_PLUGIN_ENTRY_NAME "junction_plugin_register"

/** Defines the entry point; the body receives `junction::PluginRegistries &name`. */
#define JUNCTION_PLUGIN(name)                                                                                          \
    static void junctionPluginBody(junction::PluginRegistries &name);                                                  \
    extern "C" __attribute__((visibility("default"))) void junction_plugin_register(                                   \
        junction::PluginRegistries *registries, int hostAbi, junction::PluginStatus *status)                           \
    {                                                                                                                  \
        status->pluginAbi = junction::kPluginAbiVersion;                                                               \
        if (hostAbi != junction::kPluginAbiVersion)                                                                    \
        {                                                                                                              \
            status->code = junction::PluginStatus::AbiMismatch;                                                        \
            return;                                                                                                    \
        }                                                                                                              \
        try                                                                                                            \
        {                                                                                                              \
            junctionPluginBody(*registries);                                                                           \
            status->code = junction::PluginStatus::Ok;                                                                 \
        }                                                                                                              \
        catch (const std::exception &e)                                                                                \
        {                                                                                                              \
            status->code = junction::PluginStatus::Failed;                                                             \
            status->error = e.what();                                                                                  \
        }                                                                                                              \
        catch (...)                                                                                                    \
        {                                                                                                              \
            status->code = junction::PluginStatus::Failed;                                                             \
            status->error = "unknown exception";                                                                       \
        }                                                                                                              \
    }                                                                                                                  \
    static void junctionPluginBody(junction::PluginRegistries &name)
