#pragma once
// Numbers in tables and messages: one rule for every report (compare, bench scale, errors).

#include <string>

namespace junction
{
    /** v with `digits` digits after the point ("12.50"); "-" when v is NaN or infinite (no value:
        an unsolved run's median, a missing target). */
    std::string formatFixed(double v, int digits);
} // namespace junction
