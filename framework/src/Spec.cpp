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
        std::string rest = text.substr(colon + 1);
        std::size_t pos = 0;
        while (pos <= rest.size())
        {
            const auto comma = rest.find(',', pos);
            const std::string item =
                trim(rest.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos));
            const auto eq = item.find('=');
            if (item.empty() || eq == std::string::npos || trim(item.substr(0, eq)).empty())
                throw ParamError("specification '" + text + "': expected key=value, got '" + item + "'");
            spec.params.emplace_back(trim(item.substr(0, eq)), trim(item.substr(eq + 1)));
            if (comma == std::string::npos)
                break;
            pos = comma + 1;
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
        std::size_t pos = 0;
        while (true)
        {
            const auto comma = list.find(',', pos);
            const std::string item =
                trim(list.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos));
            if (item.empty())
                throw ParamError("spec list '" + list + "': empty entry");
            const bool continues = item.find('=') != std::string::npos && item.find(':') == std::string::npos;
            if (!continues)
                specs.push_back(item);
            else if (!specs.empty() && specs.back().find(':') != std::string::npos)
                specs.back() += "," + item;
            else
                throw ParamError("spec list '" + list + "': '" + item +
                                 "' is a parameter with no 'name:' before it, e.g. 'rades:" + item + "'");
            if (comma == std::string::npos)
                return specs;
            pos = comma + 1;
        }
    }

    std::string toString(const Spec &spec)
    {
        std::string out = spec.name;
        for (std::size_t i = 0; i < spec.params.size(); ++i)
            out += (i == 0 ? ":" : ",") + spec.params[i].first + "=" + spec.params[i].second;
        return out;
    }

} // namespace junction
