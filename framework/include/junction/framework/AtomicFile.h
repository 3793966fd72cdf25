#pragma once
// Outputs are written atomically: to a temporary file beside the target, then renamed, so a
// reader never sees half a file and a failed run leaves nothing behind.

#include <string>
#include <string_view>

namespace junction
{
    /** Writes content to path atomically; throws std::runtime_error naming the path. Creates
        missing parent directories. */
    void writeFileAtomically(const std::string &path, std::string_view content);

    /** Appends one line and flushes it to disk (fsync) before returning: a crash after the call
        cannot lose the line, a crash during it can leave at most a truncated last line. */
    void appendLineDurably(const std::string &path, std::string_view line);

    std::string readFile(const std::string &path);
} // namespace junction
