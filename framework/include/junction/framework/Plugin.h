#pragma once
// Optimizer and problem plugins: a shared library exporting one registration entry point.
//
// A plugin source does:
//     #include <junction/framework/Plugin.h>
//     JUNCTION_PLUGIN(registries) { registries.optimizers.add<MyOptimizer>("my-opt", "what it does"); }

#include "junction/framework/Optimizer.h"
#include "junction/framework/Problem.h"
#include "junction/framework/Registry.h"

#include <string>

namespace junction
{
    /** Bumped whenever a change to Registry, Optimizer, Problem, ParamSet or ObservedProblem
        breaks binary compatibility with plugins built earlier. */
    inline constexpr int kPluginAbiVersion = 1;

    struct PluginRegistries
    {
        Registry<Optimizer> &optimizers;
        Registry<Problem> &problems;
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

    class PluginError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /** Opens the library, checks its ABI version and adds what it registers to the registries.
        Failures (unreadable file, missing entry point, ABI mismatch, a throwing plugin, a name
        already taken) throw PluginError and leave the registries unchanged. */
    void loadPlugin(const std::string &path, PluginRegistries registries);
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
