// libFuzzer target: the scenario parser. Any input must load or give a ScenarioError; anything else
// (another exception, a crash, a sanitizer report, a hang) is a finding (docs/reliability.md).
#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/ScenarioJson.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    try
    {
        const junction::planners::Scenario s = junction::planners::parseScenario(text, "fuzz.yaml");
        // What loads must write back and load again.
        junction::planners::parseScenario(junction::planners::scenarioToJson(s).dump(), "fuzz.json");
    }
    catch (const junction::planners::ScenarioError &)
    {
    }
    return 0;
}
