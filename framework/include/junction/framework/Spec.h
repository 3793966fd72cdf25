#pragma once
// Component specifications such as "rades:F=0.7,CR=0.5", from the command line or YAML.

#include "junction/framework/Params.h"

#include <string>
#include <vector>

namespace YAML
{
    class Node;
}

namespace junction
{
    struct Spec
    {
        std::string name;
        ParamValues params;
    };

    /** "name" or "name:k=v,k=v". Throws ParamError on malformed text. */
    Spec parseSpec(const std::string &text);

    /** Accepts a string ("rades:F=0.7"), a map with a `name` key and parameters beside it
        ({name: rades, F: 0.7}), or a one-entry map of name to parameters ({rades: {F: 0.7}}).
        `where` (file and field) prefixes error messages. */
    Spec specFromYaml(const YAML::Node &node, const std::string &where);

    std::string toString(const Spec &spec);

    /** Splits a comma-separated list of specs, "a,b:k=v,k2=v2,c" -> {"a", "b:k=v,k2=v2", "c"}: an
        item that holds '=' but no ':' continues the spec before it, since a spec's own parameters are
        comma-separated too. Items are trimmed; "" gives no spec. Throws ParamError for an empty item
        ("a,,b") or a k=v item with no "name:" spec before it to continue. */
    std::vector<std::string> splitSpecList(const std::string &list);
} // namespace junction
