#include "junction/framework/Format.h"

#include <cmath>
#include <cstdio>

namespace junction
{
    std::string formatFixed(double v, int digits)
    {
        if (!std::isfinite(v))
            return "-";
        const int size = std::snprintf(nullptr, 0, "%.*f", digits, v); // 1e300 has 301 digits
        std::string text(static_cast<std::size_t>(size) + 1, '\0');
        std::snprintf(text.data(), text.size(), "%.*f", digits, v);
        text.pop_back();
        return text;
    }
} // namespace junction
