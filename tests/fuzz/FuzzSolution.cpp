// libFuzzer target: the solution reader and the validator. Any input must load or give a
// SolutionError (or a ScenarioError for its scenario), and validation must end in bounded time.
#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Solution.h"
#include "junction/planners/scenario/Validator.h"

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace junction::planners;
    nlohmann::json j;
    try
    {
        j = nlohmann::json::parse(reinterpret_cast<const char *>(data), reinterpret_cast<const char *>(data) + size);
    }
    catch (const nlohmann::json::exception &)
    {
        return 0; // readSolution turns these into SolutionError with the file (test_reader_robustness)
    }
    try
    {
        const Solution solution = solutionFromJson(j, "fuzz.json");
        ValidationSettings settings;
        settings.maxStepsPerCheck = 20000; // the bound holds at any value; small keeps inputs fast
        validateSolution(solution, settings);
    }
    catch (const SolutionError &)
    {
    }
    catch (const ScenarioError &)
    {
    }
    return 0;
}
