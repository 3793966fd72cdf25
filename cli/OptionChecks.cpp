#include "Commands.h"

namespace junction::cli
{
    CLI::Validator positiveInteger()
    {
        return CLI::Validator(
            [](std::string &value) -> std::string
            {
                std::size_t used = 0;
                long long v = 0;
                try
                {
                    v = std::stoll(value, &used);
                }
                catch (const std::exception &)
                {
                    used = 0;
                }
                if (used != value.size() || v < 1)
                    return "must be a positive integer, got '" + value + "'";
                return {};
            },
            "POSITIVE");
    }
} // namespace junction::cli
