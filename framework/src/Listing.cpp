#include "junction/framework/Registry.h"

#include <algorithm>

namespace junction
{
    std::string formatListing(const std::vector<std::pair<std::string, std::string>> &rows,
                              const std::vector<ParamSet> &params, bool verbose)
    {
        std::size_t width = 0;
        for (const auto &row : rows)
            width = std::max(width, row.first.size());
        std::string out;
        for (std::size_t i = 0; i < rows.size(); ++i)
        {
            out += "  " + rows[i].first + std::string(width - rows[i].first.size() + 2, ' ') + rows[i].second + "\n";
            if (!verbose)
                continue;
            for (const auto &spec : params[i].specs())
                out += "      " + spec.name + "=" + params[i].text(spec.name) + "  (" + spec.allowed() + ") " +
                       spec.help + "\n";
        }
        return out;
    }
} // namespace junction
