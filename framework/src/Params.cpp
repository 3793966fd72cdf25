#include "junction/framework/Params.h"

#include "junction/framework/Suggest.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace junction
{
    namespace
    {
        std::string formatNumber(double v)
        {
            std::ostringstream out;
            out.precision(15);
            out << v;
            return out.str();
        }

        bool parseDouble(const std::string &text, double &out)
        {
            const char *begin = text.data();
            const char *end = begin + text.size();
            auto [ptr, ec] = std::from_chars(begin, end, out);
            return ec == std::errc() && ptr == end;
        }

        std::string joined(const std::vector<std::string> &items, const char *sep)
        {
            std::string out;
            for (const auto &item : items)
                out += (out.empty() ? "" : sep) + item;
            return out;
        }
    } // namespace

    std::string ParamSpec::allowed() const
    {
        switch (type)
        {
        case ParamType::Real:
            return "a real number in [" + formatNumber(lower) + ", " + formatNumber(upper) + "]";
        case ParamType::Integer:
            return "an integer in [" + formatNumber(lower) + ", " + formatNumber(upper) + "]";
        case ParamType::Boolean:
            return "true or false";
        case ParamType::Choice:
            return "one of " + joined(choices, "|");
        case ParamType::NameOrPath:
            return "a file path or one of " + joined(choices, "|");
        }
        return {};
    }

    void ParamSet::declare(ParamSpec spec)
    {
        for (const auto &s : specs_)
            if (s.name == spec.name)
                throw ParamError(owner_ + ": parameter '" + spec.name + "' declared twice");
        const std::string value = canonical(spec, spec.defaultValue); // validates the default itself
        spec.defaultValue = value;
        specs_.push_back(std::move(spec));
        values_.push_back(value);
    }

    void ParamSet::declareReal(const std::string &name, double def, double lower, double upper, std::string help)
    {
        declare({name, ParamType::Real, formatNumber(def), lower, upper, {}, std::move(help)});
    }

    void ParamSet::declareInteger(const std::string &name, std::int64_t def, std::int64_t lower, std::int64_t upper,
                                  std::string help)
    {
        declare({name,
                 ParamType::Integer,
                 std::to_string(def),
                 static_cast<double>(lower),
                 static_cast<double>(upper),
                 {},
                 std::move(help)});
    }

    void ParamSet::declareBoolean(const std::string &name, bool def, std::string help)
    {
        declare({name, ParamType::Boolean, def ? "true" : "false", 0, 1, {}, std::move(help)});
    }

    void ParamSet::declareChoice(const std::string &name, const std::string &def, std::vector<std::string> choices,
                                 std::string help)
    {
        declare({name, ParamType::Choice, def, 0, 0, std::move(choices), std::move(help)});
    }

    void ParamSet::declareNameOrPath(const std::string &name, const std::string &def, std::vector<std::string> names,
                                     std::string help)
    {
        declare({name, ParamType::NameOrPath, def, 0, 0, std::move(names), std::move(help)});
    }

    std::string ParamSet::canonical(const ParamSpec &spec, const std::string &value) const
    {
        auto reject = [&] {
            return ParamError(owner_ + ": parameter " + spec.name + "='" + value + "' is invalid; expected " +
                              spec.allowed());
        };
        switch (spec.type)
        {
        case ParamType::Real:
        case ParamType::Integer:
        {
            double v = 0.0;
            if (!parseDouble(value, v) || !std::isfinite(v) || v < spec.lower || v > spec.upper)
                throw reject();
            if (spec.type == ParamType::Integer)
            {
                if (v != std::floor(v))
                    throw reject();
                return std::to_string(static_cast<std::int64_t>(v));
            }
            return formatNumber(v);
        }
        case ParamType::Boolean:
            if (value == "true" || value == "1" || value == "yes" || value == "on")
                return "true";
            if (value == "false" || value == "0" || value == "no" || value == "off")
                return "false";
            throw reject();
        case ParamType::Choice:
            if (std::find(spec.choices.begin(), spec.choices.end(), value) == spec.choices.end())
                throw reject();
            return value;
        case ParamType::NameOrPath:
            if (value.empty())
                throw reject();
            return value;
        }
        throw reject();
    }

    std::size_t ParamSet::find(const std::string &name) const
    {
        for (std::size_t i = 0; i < specs_.size(); ++i)
            if (specs_[i].name == name)
                return i;
        return specs_.size();
    }

    std::size_t ParamSet::indexOf(const std::string &name) const
    {
        const std::size_t i = find(name);
        if (i == specs_.size())
        {
            std::vector<std::string> names;
            for (const auto &s : specs_)
                names.push_back(s.name);
            throw ParamError(
                owner_ + ": unknown parameter '" + name + "'" + didYouMean(name, names) + "; " +
                (names.empty() ? std::string("it takes no parameters") : "allowed: " + joined(names, ", ")));
        }
        return i;
    }

    bool ParamSet::contains(const std::string &name) const
    {
        return find(name) != specs_.size();
    }

    void ParamSet::set(const std::string &name, const std::string &value)
    {
        const std::size_t i = indexOf(name);
        values_[i] = canonical(specs_[i], value);
    }

    void ParamSet::setAll(const ParamValues &values)
    {
        ParamSet copy = *this;
        for (const auto &[name, value] : values)
            copy.set(name, value);
        *this = std::move(copy);
    }

    const std::string &ParamSet::text(const std::string &name) const
    {
        return values_[indexOf(name)];
    }

    double ParamSet::real(const std::string &name) const
    {
        double v = 0.0;
        parseDouble(text(name), v);
        return v;
    }

    std::int64_t ParamSet::integer(const std::string &name) const
    {
        return static_cast<std::int64_t>(real(name));
    }

    bool ParamSet::boolean(const std::string &name) const
    {
        return text(name) == "true";
    }

    const std::string &ParamSet::choice(const std::string &name) const
    {
        return text(name);
    }

    ParamValues ParamSet::values() const
    {
        ParamValues out;
        for (std::size_t i = 0; i < specs_.size(); ++i)
            out.emplace_back(specs_[i].name, values_[i]);
        return out;
    }

    std::string ParamSet::toString() const
    {
        std::string out;
        for (const auto &[name, value] : values())
            out += (out.empty() ? "" : ",") + name + "=" + value;
        return out;
    }
} // namespace junction
