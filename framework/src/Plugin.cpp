#include "junction/framework/Plugin.h"

#include "junction/framework/CrashReport.h"

#include <dlfcn.h>
#include <filesystem>

namespace junction
{
    namespace
    {
        using EntryPoint = void (*)(PluginRegistries *, int, PluginStatus *);

        std::string dlError()
        {
            const char *e = dlerror();
            return e != nullptr ? e : "unknown error";
        }
    } // namespace

    void loadPlugin(const std::string &path, const PluginRegistries &registries)
    {
        const std::string where = "plugin '" + path + "'";
        const CrashScope crash("loading " + where); // its constructors and registration run here
        if (!std::filesystem::exists(path))
            throw PluginError(where + ": no such file");
        // RTLD_LOCAL keeps two plugins' symbols apart; RTLD_NOW reports missing symbols here, not mid-run.
        void *raw = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (raw == nullptr)
            throw PluginError(where + ": cannot load: " + dlError());
        std::shared_ptr<void> library(raw, [](void *handle) { dlclose(handle); });

        dlerror();
        auto entry = reinterpret_cast<EntryPoint>(dlsym(raw, JUNCTION_PLUGIN_ENTRY_NAME));
        if (entry == nullptr)
            throw PluginError(
                where +
                ": no entry point '" JUNCTION_PLUGIN_ENTRY_NAME "' (define it with JUNCTION_PLUGIN): " + dlError());

        // Register into staging registries first, so a failing plugin changes nothing.
        Registry<Optimizer> optimizers(registries.optimizers.kind());
        Registry<Problem> problems(registries.problems.kind());
        optimizers.setLibrary(library);
        problems.setLibrary(library);
        PluginRegistries staging{optimizers, problems};
        std::vector<std::shared_ptr<void>> stagedOffers;
        for (const PluginRegistries::Offer &o : registries.offers())
        {
            stagedOffers.push_back(o.stage(o.registry));
            o.setLibrary(stagedOffers.back().get(), library);
            PluginRegistries::Offer staged = o;
            staged.registry = stagedOffers.back().get();
            staging.addOffer(std::move(staged));
        }
        PluginStatus status;
        try
        {
            entry(&staging, kPluginAbiVersion, &status);
        }
        catch (const std::exception &e)
        {
            throw PluginError(where + ": registration threw: " + e.what());
        }
        if (status.code == PluginStatus::AbiMismatch)
            throw PluginError(where + " was built for plugin ABI " + std::to_string(status.pluginAbi) +
                              " but this Junction has ABI " + std::to_string(kPluginAbiVersion) +
                              "; rebuild the plugin against this Junction");
        if (status.code != PluginStatus::Ok)
            throw PluginError(where + ": registration failed: " + status.error);

        optimizers.setLibrary(nullptr);
        problems.setLibrary(nullptr);
        const auto &offers = registries.offers();
        for (std::size_t k = 0; k < offers.size(); ++k)
            offers[k].setLibrary(stagedOffers[k].get(), nullptr);
        try
        {
            for (const auto *e : optimizers.entries())
                if (registries.optimizers.contains(e->name))
                    throw RegistryError(registries.optimizers.kind() + " '" + e->name + "' is already registered");
            for (const auto *e : problems.entries())
                if (registries.problems.contains(e->name))
                    throw RegistryError(registries.problems.kind() + " '" + e->name + "' is already registered");
            for (std::size_t k = 0; k < offers.size(); ++k)
                offers[k].checkMerge(offers[k].registry, stagedOffers[k].get());
            registries.optimizers.merge(std::move(optimizers));
            registries.problems.merge(std::move(problems));
            for (std::size_t k = 0; k < offers.size(); ++k)
                offers[k].merge(offers[k].registry, stagedOffers[k].get());
        }
        catch (const RegistryError &e)
        {
            throw PluginError(where + ": " + e.what());
        }
    }
} // namespace junction
