#pragma once
// Road networks as scenarios: a grid of four-way crosses with queues on every entry (`junction
// generate grid`; geometry in docs/scenarios.md, "Road networks").

#include <cstdint>
#include <stdexcept>
#include <string>

namespace junction::planners
{
    struct GridOptions
    {
        int rows = 2;
        int cols = 2;
        int robots = 16;
        std::uint64_t seed = 1;
        /** Scenario name; empty gives grid-<rows>x<cols>-<robots> (and -s<seed> for a seed other than 1). */
        std::string name;
    };

    /** Thrown for options the grid cannot hold; the message names the option. */
    class GridOptionsError : public std::invalid_argument
    {
    public:
        using std::invalid_argument::invalid_argument;
    };

    /** Most robots a rows x cols grid can queue (12 slots on each of its 2 (rows + cols) entries). */
    int gridCapacity(int rows, int cols);

    /** The scenario file (YAML) of the grid: roads 12 wide with two lanes and right-hand traffic,
        crosses 60 apart and 55 from the map edges, robots queued on the entries in turn, each sent to
        a random exit on another side (straight, one turn, or two turns through a random crossing
        road) with its own goal slot; references along lane centrelines with arc turns. The same
        options give the same text. */
    std::string gridScenarioText(const GridOptions &options);
} // namespace junction::planners
