// libFuzzer target: the results reader, one record per line. Any line must read or give a ResultsError.
#include "junction/framework/study/Results.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    std::size_t start = 0;
    while (start <= text.size())
    {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        try
        {
            const junction::RunRecord r = junction::recordFromJson(text.substr(start, end - start), "fuzz.jsonl:1");
            // What reads must write back and read again to the same record.
            const junction::RunRecord again = junction::recordFromJson(junction::toJsonLine(r), "fuzz.jsonl:2");
            if (again.run != r.run || again.evaluations != r.evaluations || again.bestX.size() != r.bestX.size())
                __builtin_trap();
        }
        catch (const junction::ResultsError &)
        {
        }
        start = end + 1;
    }
    return 0;
}
