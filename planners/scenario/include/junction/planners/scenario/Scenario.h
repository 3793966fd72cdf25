#pragma once
// Scenario files (format in docs/file-formats.md): map, obstacles, robots, reference paths.

#include "junction/planners/scenario/Geometry.h"

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace junction::planners
{
    struct RobotSpec
    {
        std::string id;
        double length = 3.2;
        double width = 0.8;
        double maxSpeed = 1.0;
        Pose start;
        Pose goal;
        /** Reference polyline from start to goal; empty until computed when the file gives none. */
        std::vector<Vec2> reference;
        /** True when the file gave no reference and the loader planned one (a ReferenceSource). */
        bool referenceComputed = false;

        OrientedBox footprint(const Pose &pose) const
        {
            return {pose, length, width};
        }
    };

    struct MapSpec
    {
        double width = 0.0;
        double height = 0.0;
        std::vector<Polygon> obstacles;
    };

    struct Scenario
    {
        std::string name;
        std::string description;
        std::string source; // file it was loaded from, for messages
        MapSpec map;
        std::vector<RobotSpec> robots;
        /** The file's planner section as text: the reference planner's reference_* settings
            (docs/file-formats.md); other keys are kept and written back, read by nothing. */
        std::map<std::string, std::string> planner;
        /** Input that loads but is most likely a mistake ("FILE:LINE:COL: field 'robots[0].reference':
            robot 'a': the reference crosses obstacle ..."); the loader also says each once (warnOnce). */
        std::vector<std::string> warnings;
    };

    /** Writes "junction: warning: MESSAGE" to stderr the first time a message is given in this
        process (a study loads its scenario once per run, and says it once). */
    void warnOnce(const std::string &message);

    /** The range of one numeric setting of the planner section (docs/file-formats.md). */
    struct PlannerSettingRange
    {
        const char *key;
        double low;
        double high;
        bool integer; // a whole number (it becomes a count or a seed)
    };

    /** The numeric reference_* settings with their ranges: the loader refuses a value outside them
        (file:line:field), so that the reference planner casts and allocates only what the ranges
        allow. */
    const std::vector<PlannerSettingRange> &referenceSettingRanges();

    /** The range of `key`, or null when the key has none. */
    const PlannerSettingRange *referenceSettingRange(const std::string &key);

    /** Empty when `text` is a number within `range`, else what was expected ("expected a whole
        number in [1, 10000000], got '1e20'"). */
    std::string checkPlannerSetting(const PlannerSettingRange &range, const std::string &text);

    /** Error in a scenario file; the message names file, line and field. */
    class ScenarioError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    class ObstacleMap;

    /** Plans a reference path for robot `robot` of a scenario whose file gives none; returns the
        polyline start -> goal, or an empty one with `why` set. The scenario layer has no planner:
        planners/ReferencePlanner.h provides one (referencePlanner()). */
    using ReferenceSource = std::function<std::vector<Vec2>(const Scenario &scenario, const ObstacleMap &map,
                                                            std::size_t robot, std::string &why)>;

    /** Loads YAML or JSON, checks it (poses inside the map, not overlapping obstacles or each other,
        non-degenerate references) and normalizes angles. Robots without a reference get one from
        `references`; without a source they keep an empty reference (enough to draw and validate,
        not to build lattices). */
    Scenario loadScenario(const std::string &path, const ReferenceSource &references = {});
    /** A path to a file, or a name (`paper-3`) looked up on scenarioSearchPath(). */
    Scenario resolveScenario(const std::string &nameOrPath, const ReferenceSource &references = {});
    /** Every robot's start (goal) pose, in scenario order. */
    std::vector<Pose> startPoses(const Scenario &scenario);
    std::vector<Pose> goalPoses(const Scenario &scenario);
    /** Named scenarios in search-path order (each folder in suite order). */
    std::vector<std::string> builtinScenarioNames();

    /** Parses scenario text (YAML or JSON); `source` names it in messages and in Scenario::source. */
    Scenario parseScenario(const std::string &text, const std::string &source, const ReferenceSource &references = {});

    /** Directory of the built-in suite: share/junction/scenarios beside an installed binary
        (<prefix>/bin/../share/...), else the source tree's planners/scenario/scenarios when it
        exists, else the configured install folder. */
    std::string scenarioDirectory();
    /** Where names are looked up: the folders of $JUNCTION_SCENARIO_PATH (':'-separated, empty
        entries skipped) in order, then scenarioDirectory(). An earlier folder's name hides a later one. */
    std::vector<std::string> scenarioSearchPath();

    struct BuiltinScenarioInfo
    {
        std::string name;
        std::string description;
        std::string path;
    };
    /** Name, description and file of every built-in, in suite order (suite.txt first, then the
        remaining files of the directory by name). Reads only the name and description keys. */
    std::vector<BuiltinScenarioInfo> builtinScenarios();
} // namespace junction::planners
