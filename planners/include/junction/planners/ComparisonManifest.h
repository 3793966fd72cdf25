#pragma once
// <out>/compare.json: the settings a comparison folder was made with. A comparison may continue in a
// folder (skip the runs it holds, add the missing ones) only with the same settings; it may add
// scenarios, planners and runs, never drop any (docs/file-formats.md#resuming-a-comparison).

#include <cstdint>
#include <string>
#include <vector>

namespace junction::planners
{
    struct ComparisonManifest
    {
        std::vector<std::string> scenarios; // scenario names, in the order given
        std::vector<std::string> planners;  // planner specs as given
        double time = 0.0;                  // seconds per run
        unsigned int runs = 0;
        std::uint64_t seed = 0;
        double maxStep = 0.0;
        double goalTolerance = 0.0;
        bool simplify = false;
        double memory = 0.0; // MB per run
    };

    /** <folder>/compare.json. */
    std::string comparisonManifestPath(const std::string &folder);

    std::string toJson(const ComparisonManifest &manifest);
    /** Throws ComparisonError naming the file when it cannot be read or parsed. */
    ComparisonManifest readComparisonManifest(const std::string &path);

    /** Throws ComparisonError unless `now` continues `before` in `folder`: the same time, seed,
        max step, goal tolerance, simplification and memory, and every scenario, planner and run of
        `before`. */
    void checkContinues(const ComparisonManifest &before, const ComparisonManifest &now, const std::string &folder);
} // namespace junction::planners
