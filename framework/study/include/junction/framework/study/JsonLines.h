#pragma once
// JSON Lines files of records: one record a line, appended durably, so a kill can damage at most the
// last line. This layer knows lines only; what a line holds is its reader's business.

#include <cstddef>
#include <string>
#include <vector>

namespace junction
{
    struct JsonLine
    {
        std::size_t number = 0; // 1-based line number, for messages
        std::string text;       // without the newline; never empty
    };

    struct JsonLinesFile
    {
        std::vector<JsonLine> lines;
        /** Bytes of the complete lines; a shorter file size means a truncated last line. */
        std::size_t completeBytes = 0;
        bool truncatedTail = false; // the file ended in a line without its newline
    };

    /** Reads the complete, non-empty lines; a missing file gives none. Throws ResultsError when the
        file exists but cannot be read. */
    JsonLinesFile readJsonLines(const std::string &path);

    /** Drops a truncated last line so that appending continues on a line boundary; returns true when
        something was removed. */
    bool repairJsonLines(const std::string &path);
} // namespace junction
