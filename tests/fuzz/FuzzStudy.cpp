// libFuzzer target: the study file parser. Any input must parse or give a StudyError or ParamError.
#include "junction/framework/Params.h"
#include "junction/framework/study/Study.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    const junction::SuiteResolver suites = [](const std::string &suite) -> std::vector<std::string>
    {
        if (suite == "analytic")
            return {"sphere:dim=2", "rosenbrock:dim=2"};
        throw junction::StudyError("unknown suite '" + suite + "'");
    };
    try
    {
        junction::parseStudy(text, "fuzz.yaml", suites);
    }
    catch (const junction::StudyError &)
    {
    }
    catch (const junction::ParamError &)
    {
    }
    return 0;
}
