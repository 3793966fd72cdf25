#include "junction/framework/PeakMemory.h"

#include <fstream>
#include <malloc.h>
#include <limits>
#include <sstream>
#include <string>

namespace junction
{
    bool resetPeakMemory()
    {
        // Memory an earlier stretch freed stays resident in malloc's arenas unless handed back; the
        // next stretch's peak would start from it.
        ::malloc_trim(0);
        std::ofstream out("/proc/self/clear_refs");
        out << "5";
        out.flush();
        return bool(out);
    }

    double peakMemoryMegabytes()
    {
        std::ifstream in("/proc/self/status");
        for (std::string line; std::getline(in, line);)
            if (line.rfind("VmHWM:", 0) == 0)
            {
                std::istringstream fields(line.substr(6));
                double kilobytes = 0.0;
                if (fields >> kilobytes)
                    return kilobytes / 1024.0;
            }
        return std::numeric_limits<double>::quiet_NaN();
    }
} // namespace junction
