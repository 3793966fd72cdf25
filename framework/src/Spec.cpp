#include "junction/framework/Spec.h"

#include <yaml-cpp/yaml.h>

namespace junction
{
    namespace
    {
        std::string trim(const std::string &s)
        {
            const auto b = s.find_first_not_of(" \t");
            if (b == std::string::npos)
                return {};
            return s.substr(b, s.find_last_not_of(" \t") - b + 1);
        }

        /** The first `wanted` at or after `from` that is outside quotes ('...' or "..."), or npos;
            `unclosed` is set when the text ends inside a quote. */
        std::size_t findOutsideQuotes(const std::string &text, char wanted, std::size_t from, bool &unclosed)
        {
            char quote = 0;
            for (std::size_t i = from; i < text.size(); ++i)
            {
                const char c = text[i];
                if (quote)
                    quote = c == quote ? 0 : quote;
                else if (c == '"' || c == '\'')
                    quote = c;
                else if (c == wanted)
                    return i;
            }
            unclosed = quote != 0;
            return std::string::npos;
        }

        /** Splits at the commas outside quotes; an unclosed quote is an error. */
        std::vector<std::string> splitTopLevel(const std::string &text, const std::string &what)
        {
            std::vector<std::string> items;
            bool unclosed = false;
            for (std::size_t pos = 0;;)
            {
                const std::size_t comma = findOutsideQuotes(text, ',', pos, unclosed);
                items.push_back(text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos));
                if (comma == std::string::npos)
                    break;
                pos = comma + 1;
            }
            if (unclosed)
                throw ParamError(what + ": unclosed quote");
            return items;
        }

        /** A value in quotes loses them: a path may hold ',' or '=' that way. */
        std::string unquote(const std::string &value)
        {
            if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') && value.back() == value.front())
                return value.substr(1, value.size() - 2);
            return value;
        }

        bool holds(const std::string &text, char wanted)
        {
            bool unclosed = false;
            return findOutsideQuotes(text, wanted, 0, unclosed) != std::string::npos;
        }

        std::string location(const YAML::Node &node, const std::string &where)
        {
            const YAML::Mark mark = node.Mark();
            return mark.line >= 0 ? where + " (line " + std::to_string(mark.line + 1) + ")" : where;
        }

        std::string scalarText(const YAML::Node &node, const std::string &where, const std::string &key)
        {
            if (!node.IsScalar())
                throw ParamError(location(node, where) + ": parameter '" + key + "' must be a scalar value");
            return node.Scalar();
        }

        /** A key of a spec map: a name, never a sequence or a map (yaml-cpp's as<std::string> would
            throw its bare "bad conversion"). */
        std::string keyText(const YAML::Node &key, const std::string &where)
        {
            if (!key.IsScalar())
                throw ParamError(location(key, where) + ": a parameter name must be a plain name, not a list or a map");
            return key.Scalar();
        }
    } // namespace

    Spec parseSpec(const std::string &text)
    {
        Spec spec;
        const auto colon = text.find(':');
        spec.name = trim(text.substr(0, colon));
        if (spec.name.empty())
            throw ParamError("specification '" + text + "': missing name before ':'");
        if (colon == std::string::npos)
            return spec;
        for (const std::string &raw : splitTopLevel(text.substr(colon + 1), "specification '" + text + "'"))
        {
            const std::string item = trim(raw);
            const auto eq = item.find('=');
            if (item.empty() || eq == std::string::npos || trim(item.substr(0, eq)).empty())
                throw ParamError("specification '" + text + "': expected key=value, got '" + item + "'");
            spec.params.emplace_back(trim(item.substr(0, eq)), unquote(trim(item.substr(eq + 1))));
        }
        return spec;
    }

    Spec specFromYaml(const YAML::Node &node, const std::string &where)
    {
        if (node.IsScalar())
            return parseSpec(node.Scalar());
        if (!node.IsMap())
            throw ParamError(location(node, where) + ": expected a name such as 'rades:F=0.7' or a map");
        Spec spec;
        if (node["name"])
        {
            spec.name = scalarText(node["name"], where, "name");
            for (const auto &kv : node)
            {
                const std::string key = keyText(kv.first, where);
                if (key != "name")
                    spec.params.emplace_back(key, scalarText(kv.second, where, key));
            }
            return spec;
        }
        if (node.size() != 1)
            throw ParamError(location(node, where) + ": a map needs a 'name' key or exactly one entry name: {params}");
        const auto kv = *node.begin();
        spec.name = keyText(kv.first, where);
        if (kv.second.IsNull())
            return spec;
        if (!kv.second.IsMap())
            throw ParamError(location(kv.second, where) + ": parameters of '" + spec.name + "' must be a map");
        for (const auto &p : kv.second)
        {
            const std::string key = keyText(p.first, where);
            spec.params.emplace_back(key, scalarText(p.second, where, key));
        }
        return spec;
    }

    std::vector<std::string> splitSpecList(const std::string &list)
    {
        std::vector<std::string> specs;
        if (trim(list).empty())
            return specs;
        for (const std::string &raw : splitTopLevel(list, "spec list '" + list + "'"))
        {
            const std::string item = trim(raw);
            if (item.empty())
                throw ParamError("spec list '" + list + "': empty entry");
            const bool continues = holds(item, '=') && !holds(item.substr(0, item.find('=')), ':');
            if (!continues)
                specs.push_back(item);
            else if (!specs.empty() && specs.back().find(':') != std::string::npos)
                specs.back() += "," + item;
            else
                throw ParamError("spec list '" + list + "': '" + item +
                                 "' is a parameter with no 'name:' before it, e.g. 'rades:" + item + "'");
        }
        return specs;
    }

    std::string toString(const Spec &spec)
    {
        std::string out = spec.name;
        for (std::size_t i = 0; i < spec.params.size(); ++i)
        {
            const std::string &v = spec.params[i].second;
            const bool quote = v.find_first_of(",:='\" ") != std::string::npos;
            const std::string q = v.find('"') == std::string::npos ? "\"" : "'";
            out += (i == 0 ? ":" : ",") + spec.params[i].first + "=" + (quote ? q + v + q : v);
        }
        return out;
    }

} // namespace junction
