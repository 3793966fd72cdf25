#pragma once
// String-keyed factories (the IOH/Nevergrad registry): one class may serve several names
// (presets), duplicate names are errors, and objects made by a plugin keep its library loaded.

#include "junction/framework/Params.h"
#include "junction/framework/Spec.h"

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace junction
{
    class RegistryError : public std::invalid_argument
    {
    public:
        using std::invalid_argument::invalid_argument;
    };

    template <class T> class Registry
    {
    public:
        using Schema = std::function<ParamSet()>;
        using Factory = std::function<std::unique_ptr<T>(const ParamSet &)>;

        struct Entry
        {
            // First member, so it is destroyed last: schema and build may hold plugin code.
            std::shared_ptr<void> library; // keeps a plugin loaded while its entries or objects live
            std::string name;
            std::string description;
            Schema schema;
            Factory build;
            ParamValues preset; // values the name fixes on top of the schema's defaults
        };

        /** kind ("optimizer", "problem") names the registry in error messages. */
        explicit Registry(std::string kind)
          : kind_(std::move(kind))
        {
        }

        void add(const std::string &name, std::string description, Schema schema, Factory build,
                 ParamValues preset = {})
        {
            if (name.empty())
                throw RegistryError(kind_ + " registry: empty name");
            if (entries_.count(name) != 0)
                throw RegistryError(kind_ + " '" + name + "' is already registered");
            Entry entry{library_, name, std::move(description), std::move(schema), std::move(build), std::move(preset)};
            parameters(entry); // a preset that its own schema rejects is a programming error: fail now
            entries_.emplace(name, std::move(entry));
        }

        /** Registers class C, which provides `static ParamSet parameters()` and `C(const ParamSet&)`. */
        template <class C> void add(const std::string &name, std::string description, ParamValues preset = {})
        {
            add(
                name, std::move(description), [] { return C::parameters(); },
                [](const ParamSet &params) { return std::make_unique<C>(params); }, std::move(preset));
        }

        bool contains(const std::string &name) const
        {
            return entries_.count(name) != 0;
        }

        const Entry &entry(const std::string &name) const
        {
            auto it = entries_.find(name);
            if (it == entries_.end())
                throw RegistryError("unknown " + kind_ + " '" + name + "'; known: " + names());
            return it->second;
        }

        /** Entries sorted by name. */
        std::vector<const Entry *> entries() const
        {
            std::vector<const Entry *> out;
            for (const auto &[name, entry] : entries_)
                out.push_back(&entry);
            return out;
        }

        std::string names() const
        {
            std::string out;
            for (const auto &[name, entry] : entries_)
                out += (out.empty() ? "" : ", ") + name;
            return out;
        }

        /** The parameters of a name with its preset applied: what `create` starts from. */
        ParamSet parameters(const std::string &name) const
        {
            return parameters(entry(name));
        }

        std::shared_ptr<T> create(const Spec &spec) const
        {
            const Entry &e = entry(spec.name);
            ParamSet params = parameters(e);
            params.setAll(spec.params);
            std::unique_ptr<T> object = e.build(params);
            // The deleter runs host code and holds the library until the object is gone.
            return std::shared_ptr<T>(object.release(), [library = e.library](T *p) { delete p; });
        }

        std::shared_ptr<T> create(const std::string &specText) const
        {
            return create(parseSpec(specText));
        }

        /** Moves every entry of other into this registry; all or nothing on duplicates. */
        void merge(Registry &&other)
        {
            for (const auto &[name, entry] : other.entries_)
                if (entries_.count(name) != 0)
                    throw RegistryError(kind_ + " '" + name + "' is already registered");
            entries_.merge(other.entries_);
        }

        /** Entries added from now on hold this library handle (set while a plugin registers). */
        void setLibrary(std::shared_ptr<void> library)
        {
            library_ = std::move(library);
        }

        const std::string &kind() const
        {
            return kind_;
        }

    private:
        static ParamSet parameters(const Entry &e)
        {
            ParamSet params = e.schema();
            params.setOwner(e.name);
            params.setAll(e.preset);
            return params;
        }

        std::string kind_;
        std::map<std::string, Entry> entries_;
        std::shared_ptr<void> library_;
    };

    /** Formats "name  description" lines; with verbose, each parameter with type, default and help. */
    std::string formatListing(const std::vector<std::pair<std::string, std::string>> &rows,
                              const std::vector<ParamSet> &params, bool verbose);

    template <class T> std::string listing(const Registry<T> &registry, bool verbose)
    {
        std::vector<std::pair<std::string, std::string>> rows;
        std::vector<ParamSet> params;
        for (const auto *entry : registry.entries())
        {
            rows.emplace_back(entry->name, entry->description);
            params.push_back(registry.parameters(entry->name));
        }
        return formatListing(rows, params, verbose);
    }
} // namespace junction
