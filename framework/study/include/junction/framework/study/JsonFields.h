#pragma once
// Range-checked reads of a record's fields, for every reader of the project's JSON files (study
// results and manifests, compare records and compare.json): nlohmann's get<unsigned>() casts a
// fractional or out-of-range number, which is undefined behaviour, and its messages name neither
// the file nor the field.

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

namespace junction
{
    /** A whole number in T's range (an integral T other than bool). */
    template <class T> bool isWholeIn(const nlohmann::json &v)
    {
        constexpr auto low = static_cast<std::int64_t>(std::numeric_limits<T>::min());
        constexpr auto high = static_cast<std::uint64_t>(std::numeric_limits<T>::max());
        if (v.is_number_unsigned())
            return v.get<std::uint64_t>() <= high;
        if (!v.is_number_integer())
            return false;
        const auto x = v.get<std::int64_t>();
        return x >= low && (x < 0 || static_cast<std::uint64_t>(x) <= high);
    }

    /** `j[key]` as T, or Error("WHERE: record has no field 'KEY'" / "WHERE: field 'KEY': ..."):
        an integral T (or the items of a vector of one) must be a whole number in T's range. */
    template <class T, class Error> T jsonField(const nlohmann::json &j, const char *key, const std::string &where)
    {
        const auto it = j.find(key);
        if (it == j.end())
            throw Error(where + ": record has no field '" + key + "'");
        auto check = [&](const nlohmann::json &v, auto type)
        {
            using I = decltype(type);
            if (!isWholeIn<I>(v))
                throw Error(where + ": field '" + key + "': expected a whole number in [" +
                            std::to_string(std::numeric_limits<I>::min()) + ", " +
                            std::to_string(std::numeric_limits<I>::max()) + "], got " + v.dump());
        };
        if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>)
            check(*it, T{});
        if constexpr (std::is_same_v<T, std::vector<std::size_t>>)
            if (it->is_array())
                for (const nlohmann::json &v : *it)
                    check(v, std::size_t{});
        try
        {
            return it->get<T>();
        }
        catch (const nlohmann::json::exception &e)
        {
            throw Error(where + ": field '" + key + "': " + e.what());
        }
    }
} // namespace junction
