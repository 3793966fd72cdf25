// libFuzzer target: the CommonRoad importer (pugixml, then lanelets, intersections, queues and the
// map's cells). Any input must import or give a ScenarioError; anything else (another exception, a
// crash, a sanitizer report, a hang, more than the fuzzer's memory) is a finding (docs/reliability.md).
#include "junction/planners/scenario/CommonRoad.h"
#include "junction/planners/scenario/ScenarioJson.h"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    // The importer reads a file (as `junction import commonroad` does): one per process, rewritten.
    static const std::string path = "/tmp/junction-fuzz-commonroad-" + std::to_string(::getpid()) + ".xml";
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
    junction::planners::CommonRoadImport options;
    options.robots = 2;
    try
    {
        const junction::planners::Scenario s = junction::planners::importCommonRoad(path, options);
        // What imports must load back as a scenario file.
        junction::planners::parseScenario(junction::planners::scenarioToJson(s).dump(), "fuzz.json");
    }
    catch (const junction::planners::ScenarioError &)
    {
    }
    return 0;
}
