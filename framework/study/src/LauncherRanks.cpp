#include "junction/framework/study/LauncherRanks.h"

#include <cstdlib>
#include <string>

namespace junction
{
    std::size_t launcherRanks()
    {
        for (const char *name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"})
            if (const char *value = std::getenv(name))
            {
                try
                {
                    const unsigned long n = std::stoul(value);
                    if (n >= 1)
                        return n;
                }
                catch (const std::exception &)
                {
                }
            }
        return 1;
    }
} // namespace junction
