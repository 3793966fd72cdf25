#include "junction/framework/study/JsonLines.h"

#include "junction/framework/study/Results.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace junction
{
    JsonLinesFile readJsonLines(const std::string &path)
    {
        JsonLinesFile out;
        std::ifstream in(path, std::ios::binary);
        if (!in)
        {
            if (errno == ENOENT)
                return out;
            throw ResultsError("cannot read '" + path + "': " + std::strerror(errno));
        }
        std::ostringstream buffer;
        buffer << in.rdbuf();
        const std::string text = buffer.str();
        std::size_t start = 0, number = 0;
        while (start < text.size())
        {
            ++number;
            const auto end = text.find('\n', start);
            if (end == std::string::npos)
            {
                out.truncatedTail = true; // the write of this line was cut: its run did not finish
                break;
            }
            if (end > start)
                out.lines.push_back({number, text.substr(start, end - start)});
            start = end + 1;
            out.completeBytes = start;
        }
        return out;
    }

    bool repairJsonLines(const std::string &path)
    {
        const JsonLinesFile file = readJsonLines(path);
        if (!file.truncatedTail)
            return false;
        if (::truncate(path.c_str(), static_cast<off_t>(file.completeBytes)) != 0)
            throw ResultsError("cannot truncate '" + path + "': " + std::strerror(errno));
        return true;
    }
} // namespace junction
