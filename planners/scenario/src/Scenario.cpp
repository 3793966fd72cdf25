// Scenario loader: YAML (or JSON, a subset of YAML) -> Scenario, with messages that name the file,
// the line and the field of every error.

#include "junction/planners/scenario/Scenario.h"

#include "junction/framework/AtomicFile.h"
#include "junction/framework/Rng.h"
#include "junction/framework/Suggest.h"
#include "junction/planners/scenario/CommonRoad.h"
#include "junction/planners/scenario/ObstacleMap.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <numbers>
#include <set>
#include <sstream>
#include <yaml-cpp/yaml.h>

namespace junction::planners
{
    namespace
    {
        /** Points closer than this are the same point (references, polygon vertices). */
        constexpr double samePointTolerance = 1e-9;
        /** A reference must start and end within this distance of the start and goal positions. */
        constexpr double endpointTolerance = 1e-3;
        /** Largest map side: every count derived from a distance (sweep samples, lattice layers)
            then fits its integer type. */
        constexpr double maxMapSize = 1e6;

        std::string formatNumber(double v)
        {
            std::ostringstream out;
            out << v;
            return out.str();
        }

        /** Well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF). */
        bool validUtf8(const std::string &text)
        {
            std::size_t i = 0;
            while (i < text.size())
            {
                const auto c = static_cast<unsigned char>(text[i]);
                std::size_t n = 0;
                std::uint32_t cp = 0;
                if (c < 0x80)
                {
                    ++i;
                    continue;
                }
                if (c >= 0xC2 && c <= 0xDF)
                    n = 1, cp = c & 0x1F;
                else if (c >= 0xE0 && c <= 0xEF)
                    n = 2, cp = c & 0x0F;
                else if (c >= 0xF0 && c <= 0xF4)
                    n = 3, cp = c & 0x07;
                else
                    return false;
                if (i + n >= text.size())
                    return false;
                for (std::size_t k = 1; k <= n; ++k)
                {
                    const auto d = static_cast<unsigned char>(text[i + k]);
                    if ((d & 0xC0) != 0x80)
                        return false;
                    cp = (cp << 6) | (d & 0x3F);
                }
                if ((n == 2 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) ||
                    (n == 3 && (cp < 0x10000 || cp > 0x10FFFF)))
                    return false;
                i += n + 1;
            }
            return true;
        }

        std::string formatPoint(Vec2 p)
        {
            return "(" + formatNumber(p.x) + ", " + formatNumber(p.y) + ")";
        }

        class Parser
        {
        public:
            explicit Parser(std::string source)
              : source_(std::move(source))
            {
            }

            const std::string &source() const
            {
                return source_;
            }

            /** "file:line:column: field 'f': message", the place taken from the node (1-based). */
            std::string at(const YAML::Mark &mark, const std::string &field, const std::string &message) const
            {
                std::string where = source_;
                if (mark.line >= 0)
                    where += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
                return where + (field.empty() ? "" : ": field '" + field + "'") + ": " + message;
            }
            [[noreturn]] void fail(const YAML::Mark &mark, const std::string &field, const std::string &message) const
            {
                throw ScenarioError(at(mark, field, message));
            }

            /** A required key of a map; a missing key is reported at the map. */
            YAML::Node required(const YAML::Node &map, const std::string &key, const std::string &field) const
            {
                YAML::Node node = map[key];
                if (!node.IsDefined() || node.IsNull())
                    fail(map.Mark(), field, "missing (required)");
                return node;
            }

            void expectMap(const YAML::Node &node, const std::string &field) const
            {
                if (!node.IsMap())
                    fail(node.Mark(), field, "expected a mapping of keys to values");
            }

            void expectSequence(const YAML::Node &node, const std::string &field, const std::string &what) const
            {
                if (!node.IsSequence())
                    fail(node.Mark(), field, "expected " + what);
            }

            std::string text(const YAML::Node &node, const std::string &field) const
            {
                if (!node.IsScalar())
                    fail(node.Mark(), field, "expected a string");
                if (!validUtf8(node.Scalar()))
                    fail(node.Mark(), field, "expected UTF-8 text"); // it is written back as JSON
                return node.Scalar();
            }

            double number(const YAML::Node &node, const std::string &field) const
            {
                if (!node.IsScalar())
                    fail(node.Mark(), field, "expected a number");
                double value = 0.0;
                if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value))
                    fail(node.Mark(), field, "expected a finite number, got '" + node.Scalar() + "'");
                return value;
            }

            bool boolean(const YAML::Node &node, const std::string &field) const
            {
                bool value = false;
                if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
                    fail(node.Mark(), field, "expected true or false");
                return value;
            }

            double positive(const YAML::Node &node, const std::string &field) const
            {
                const double value = number(node, field);
                if (value <= 0.0)
                    fail(node.Mark(), field, "expected a positive number, got " + formatNumber(value));
                return value;
            }

            std::vector<double> numbers(const YAML::Node &node, const std::string &field, std::size_t count,
                                        const std::string &what) const
            {
                if (!node.IsSequence() || node.size() != count)
                    fail(node.Mark(), field, "expected " + what);
                std::vector<double> values;
                for (std::size_t i = 0; i < count; ++i)
                    values.push_back(number(node[i], field + "[" + std::to_string(i) + "]"));
                return values;
            }

            Vec2 point(const YAML::Node &node, const std::string &field) const
            {
                const auto v = numbers(node, field, 2, "a point [x, y]");
                return {v[0], v[1]};
            }

            Pose pose(const YAML::Node &node, const std::string &field) const
            {
                const auto v = numbers(node, field, 3,
                                       std::string("a pose [x, y, theta] (theta in ") +
                                           (degrees_ ? "degrees, units: {angle: deg})" : "radians)"));
                // Degrees written as radians: a heading beyond one turn is no one's intent in radians.
                if (!degrees_ && std::abs(v[2]) > 2.0 * std::numbers::pi + 1e-9)
                    fail(node[2].Mark(), field + "[2]",
                         "heading " + node[2].Scalar() + " is more than one turn in radians; for " + node[2].Scalar() +
                             " degrees write " + formatNumber(v[2] * std::numbers::pi / 180.0) +
                             " or set units: {angle: deg}");
                return {v[0], v[1], normalizeAngle(degrees_ ? v[2] * std::numbers::pi / 180.0 : v[2])};
            }

            void setDegrees(bool degrees)
            {
                degrees_ = degrees;
            }
            bool degrees() const
            {
                return degrees_;
            }

            /** Every key of `map` must be one of `known`; a typo gets "did you mean". */
            void checkKeys(const YAML::Node &map, const std::string &field, const std::vector<std::string> &known) const
            {
                for (const auto &kv : map)
                {
                    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
                    if (std::find(known.begin(), known.end(), key) != known.end())
                        continue;
                    std::string list;
                    for (const auto &k : known)
                        list += (list.empty() ? "" : ", ") + k;
                    const std::string where = field.empty() ? key : field + "." + key;
                    const std::string hint = didYouMean(key, known);
                    fail(kv.first.Mark(), where,
                         "unknown key '" + key + "'" + (hint.empty() ? "; expected one of " + list : hint));
                }
            }

        private:
            std::string source_;
            bool degrees_ = false;
        };

        double cross(Vec2 o, Vec2 a, Vec2 b)
        {
            return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
        }

        bool samePoint(Vec2 a, Vec2 b, double tolerance)
        {
            return std::hypot(a.x - b.x, a.y - b.y) <= tolerance;
        }

        /** Convex polygon, returned counter-clockwise: a clockwise one is reversed (documented in
            docs/scenarios.md), a non-convex, self-intersecting or degenerate one is rejected. */
        Polygon parseObstacle(const Parser &p, const YAML::Node &node, const std::string &field)
        {
            p.expectSequence(node, field, "a polygon: a list of at least 3 points [x, y]");
            Polygon poly;
            for (std::size_t i = 0; i < node.size(); ++i)
                poly.push_back(p.point(node[i], field + "[" + std::to_string(i) + "]"));
            if (poly.size() > 3 && samePoint(poly.front(), poly.back(), samePointTolerance))
                poly.pop_back(); // an explicitly closed ring
            if (poly.size() < 3)
                p.fail(node.Mark(), field, "a polygon needs at least 3 vertices, got " + std::to_string(poly.size()));
            for (std::size_t i = 0; i < poly.size(); ++i)
                if (samePoint(poly[i], poly[(i + 1) % poly.size()], samePointTolerance))
                    p.fail(node.Mark(), field, "repeated vertex " + formatPoint(poly[i]));
            double area2 = 0.0;
            for (std::size_t i = 0; i < poly.size(); ++i)
                area2 += poly[i].x * poly[(i + 1) % poly.size()].y - poly[(i + 1) % poly.size()].x * poly[i].y;
            if (std::abs(area2) <= 1e-12)
                p.fail(node.Mark(), field, "degenerate polygon (zero area)");
            if (area2 < 0.0)
                std::reverse(poly.begin(), poly.end());
            double turning = 0.0;
            const std::size_t n = poly.size();
            for (std::size_t i = 0; i < n; ++i)
            {
                const Vec2 a = poly[i], b = poly[(i + 1) % n], c = poly[(i + 2) % n];
                const double scale = std::hypot(b.x - a.x, b.y - a.y) * std::hypot(c.x - b.x, c.y - b.y);
                if (cross(a, b, c) < -1e-12 * scale)
                    p.fail(node.Mark(), field, "polygon is not convex (reflex vertex " + formatPoint(b) + ")");
                turning += angleDifference(std::atan2(b.y - a.y, b.x - a.x), std::atan2(c.y - b.y, c.x - b.x));
            }
            if (turning > 2.0 * std::numbers::pi + 1e-6)
                p.fail(node.Mark(), field, "polygon is self-intersecting (it winds more than once)");
            return poly;
        }

        /** Removes repeated points and checks the ends against the start and goal positions. */
        std::vector<Vec2> parseReference(const Parser &p, const YAML::Node &node, const std::string &field,
                                         const RobotSpec &robot)
        {
            p.expectSequence(node, field, "a polyline: a list of points [x, y] from start to goal");
            std::vector<Vec2> points;
            for (std::size_t i = 0; i < node.size(); ++i)
            {
                const Vec2 q = p.point(node[i], field + "[" + std::to_string(i) + "]");
                if (points.empty() || !samePoint(points.back(), q, samePointTolerance))
                    points.push_back(q);
            }
            if (node.size() < 2)
                p.fail(node.Mark(), field, "a reference needs at least 2 points, got " + std::to_string(node.size()));
            if (points.size() < 2)
                p.fail(node.Mark(), field, "the reference has zero length");
            const Vec2 start{robot.start.x, robot.start.y};
            const Vec2 goal{robot.goal.x, robot.goal.y};
            if (!samePoint(points.front(), start, endpointTolerance))
                p.fail(node[0].Mark(), field + "[0]",
                       "first point " + formatPoint(points.front()) + " is not at the start " + formatPoint(start));
            if (!samePoint(points.back(), goal, endpointTolerance))
                p.fail(node[node.size() - 1].Mark(), field + "[" + std::to_string(node.size() - 1) + "]",
                       "last point " + formatPoint(points.back()) + " is not at the goal " + formatPoint(goal));
            points.front() = start; // exact, so lattice point q^1 is the start and q^R the goal
            points.back() = goal;
            return points;
        }

        struct RobotDefaults
        {
            double length = 3.2;
            double width = 0.8;
            double maxSpeed = 1.0;
        };

        RobotDefaults parseDefaults(const Parser &p, const YAML::Node &node)
        {
            RobotDefaults d;
            if (!node.IsDefined() || node.IsNull())
                return d;
            p.expectMap(node, "robot_defaults");
            p.checkKeys(node, "robot_defaults", {"length", "width", "max_speed"});
            if (node["length"])
                d.length = p.positive(node["length"], "robot_defaults.length");
            if (node["width"])
                d.width = p.positive(node["width"], "robot_defaults.width");
            if (node["max_speed"])
                d.maxSpeed = p.positive(node["max_speed"], "robot_defaults.max_speed");
            return d;
        }

        std::string describePose(const Pose &pose)
        {
            return "(" + formatNumber(pose.x) + ", " + formatNumber(pose.y) + ", " + formatNumber(pose.theta) + ")";
        }

        /** Semantic checks of start and goal footprints, reported at the robot's entry. */
        void checkPoses(const Parser &p, const Scenario &s, const ObstacleMap &checker,
                        const std::vector<YAML::Node> &robotNodes)
        {
            for (std::size_t i = 0; i < s.robots.size(); ++i)
            {
                const RobotSpec &r = s.robots[i];
                const std::string field = "robots[" + std::to_string(i) + "]";
                for (const char *which : {"start", "goal"})
                {
                    const bool isStart = std::string(which) == "start";
                    const Pose &pose = isStart ? r.start : r.goal;
                    const YAML::Mark mark = robotNodes[i][which].Mark();
                    const OrientedBox box = r.footprint(pose);
                    if (!checker.insideMap(box))
                        p.fail(mark, field + "." + which,
                               "robot '" + r.id + "' " + which + " " + describePose(pose) +
                                   ": the footprint leaves the map [0, " + formatNumber(s.map.width) + "] x [0, " +
                                   formatNumber(s.map.height) + "]");
                    const int k = checker.overlappingObstacle(box);
                    if (k >= 0)
                        p.fail(mark, field + "." + which,
                               "robot '" + r.id + "' " + which + " " + describePose(pose) +
                                   ": the footprint overlaps obstacle map.obstacles[" + std::to_string(k) + "]");
                    for (std::size_t j = 0; j < i; ++j)
                    {
                        const RobotSpec &o = s.robots[j];
                        if (overlaps(box, o.footprint(isStart ? o.start : o.goal)))
                            p.fail(mark, field + "." + which,
                                   "robot '" + r.id + "' " + which + " overlaps the " + which + " of robot '" + o.id +
                                       "' (robots[" + std::to_string(j) + "])");
                    }
                }
            }
        }

        /** Warnings for input that loads but is most likely a mistake (docs/reliability.md): a given
            reference whose polyline crosses an obstacle (the lattice is built around it, so the
            robot's lattice may be cut there), and a map far larger than the robots' region. */
        void checkSuspicious(const Parser &p, Scenario &s, const ObstacleMap &checker,
                             const std::vector<YAML::Node> &robotNodes)
        {
            for (std::size_t i = 0; i < s.robots.size(); ++i)
            {
                const RobotSpec &r = s.robots[i];
                if (r.reference.empty() || r.referenceComputed)
                    continue;
                for (std::size_t k = 1; k < r.reference.size(); ++k)
                {
                    const Vec2 a = r.reference[k - 1], b = r.reference[k];
                    const double length = std::hypot(b.x - a.x, b.y - a.y);
                    // The segment as a box of no width: the obstacles' interiors it enters.
                    const OrientedBox segment{
                        {0.5 * (a.x + b.x), 0.5 * (a.y + b.y), std::atan2(b.y - a.y, b.x - a.x)}, length, 1e-9};
                    const int hit = length > 0.0 ? checker.overlappingObstacle(segment) : -1;
                    if (hit < 0)
                        continue;
                    s.warnings.push_back(p.at(robotNodes[i]["reference"].Mark(),
                                              "robots[" + std::to_string(i) + "].reference",
                                              "robot '" + r.id + "': the reference crosses obstacle map.obstacles[" +
                                                  std::to_string(hit) + "] between points " + std::to_string(k - 1) +
                                                  " and " + std::to_string(k) + "; its lattice may not get past it"));
                    break;
                }
            }
            // The reference planner's region rule (ReferencePlanner.cpp): padded box of the trips.
            double xlo = 1e300, ylo = 1e300, xhi = -1e300, yhi = -1e300, pad = 20.0;
            for (const RobotSpec &r : s.robots)
            {
                for (const Pose &q : {r.start, r.goal})
                    xlo = std::min(xlo, q.x), xhi = std::max(xhi, q.x), ylo = std::min(ylo, q.y),
                    yhi = std::max(yhi, q.y);
                for (const Vec2 &q : r.reference)
                    xlo = std::min(xlo, q.x), xhi = std::max(xhi, q.x), ylo = std::min(ylo, q.y),
                    yhi = std::max(yhi, q.y);
                pad = std::max({pad, 4.0 * r.length, 0.5 * std::hypot(r.goal.x - r.start.x, r.goal.y - r.start.y)});
            }
            const double w = std::min(s.map.width, xhi + pad) - std::max(0.0, xlo - pad);
            const double h = std::min(s.map.height, yhi + pad) - std::max(0.0, ylo - pad);
            if (s.map.width * s.map.height > 16.0 * w * h)
                s.warnings.push_back(p.at(YAML::Mark::null_mark(), "map.size",
                                          "the map (" + formatNumber(s.map.width) + " x " + formatNumber(s.map.height) +
                                              ") is more than 16 times the robots' region (" + formatNumber(w) + " x " +
                                              formatNumber(h) +
                                              " around their starts, goals and references); planning "
                                              "keeps to the region where it can, but check the map's size and units"));
        }

        /** A start (goal) heading must roughly follow the reference where it leaves (reaches) the
            pose: more than 90 degrees off is a contradiction, most often degrees written as radians. */
        void checkHeadings(const Parser &p, const Scenario &s, const std::vector<YAML::Node> &robotNodes)
        {
            for (std::size_t i = 0; i < s.robots.size(); ++i)
            {
                const RobotSpec &r = s.robots[i];
                if (r.reference.size() < 2)
                    continue;
                for (const bool isStart : {true, false})
                {
                    const Pose &pose = isStart ? r.start : r.goal;
                    const Vec2 a = isStart ? r.reference[0] : r.reference[r.reference.size() - 2];
                    const Vec2 b = isStart ? r.reference[1] : r.reference.back();
                    const double direction = std::atan2(b.y - a.y, b.x - a.x);
                    const double off = std::abs(angleDifference(pose.theta, direction));
                    if (off <= std::numbers::pi / 2.0 + 1e-9)
                        continue;
                    const char *which = isStart ? "start" : "goal";
                    const YAML::Node node = robotNodes[i][which];
                    const std::string written = node.IsSequence() && node.size() == 3 ? node[2].Scalar() : "?";
                    const double degreesOff = off * 180.0 / std::numbers::pi;
                    std::string hint =
                        p.degrees()
                            ? ""
                            : "; headings are in radians: for " + written + " degrees write " +
                                  formatNumber(std::stod(written == "?" ? "0" : written) * std::numbers::pi / 180.0) +
                                  ", or set units: {angle: deg}";
                    p.fail(node.Mark(), "robots[" + std::to_string(i) + "]." + which,
                           "robot '" + r.id + "' " + which + " heading " + written + " is " +
                               formatNumber(std::round(degreesOff)) + " degrees off the direction of its reference " +
                               (isStart ? "where it starts (" : "where it ends (") + formatNumber(direction) + " rad)" +
                               hint);
                }
            }
        }

        std::string plannerValue(const Parser &p, const YAML::Node &node, const std::string &field)
        {
            if (!node.IsScalar())
                p.fail(node.Mark(), field, "expected a scalar value (number, string or boolean)");
            if (!validUtf8(node.Scalar()))
                p.fail(node.Mark(), field, "expected UTF-8 text");
            return node.Scalar();
        }

        std::string fileStem(const std::string &source)
        {
            return std::filesystem::path(source).stem().string();
        }
    } // namespace

    const std::vector<PlannerSettingRange> &referenceSettingRanges()
    {
        // Wide enough for any real map, narrow enough that counts fit their types and a reference
        // stays a few hundred thousand points (see docs/reliability.md).
        static const std::vector<PlannerSettingRange> ranges{
            {"reference_corner_radius", 1e-3, 1e4, false},
            {"reference_iterations", 1, 1e7, true},
            {"reference_margin", 0.0, 1e3, false},
            {"reference_spacing", 1e-2, 1e4, false},
            {"reference_seed", 0, 9007199254740992.0, true}, // 2^53: every whole number up to it is exact
            {"reference_attempts", 1, 1000, true}};
        return ranges;
    }

    const PlannerSettingRange *referenceSettingRange(const std::string &key)
    {
        for (const PlannerSettingRange &r : referenceSettingRanges())
            if (key == r.key)
                return &r;
        return nullptr;
    }

    std::string checkPlannerSetting(const PlannerSettingRange &range, const std::string &text)
    {
        std::size_t used = 0;
        double value = 0.0;
        try
        {
            value = std::stod(text, &used);
        }
        catch (const std::exception &)
        {
            used = 0;
        }
        if (used == text.size() && std::isfinite(value) && value >= range.low && value <= range.high &&
            (!range.integer || value == std::floor(value)))
            return "";
        return std::string("expected a ") + (range.integer ? "whole number" : "number") + " in [" +
               formatNumber(range.low) + ", " + formatNumber(range.high) + "], got '" + text + "'";
    }

    void warnOnce(const std::string &message)
    {
        static std::mutex mutex;
        static std::set<std::string> said;
        const std::lock_guard<std::mutex> lock(mutex);
        if (said.insert(message).second)
            std::cerr << "junction: warning: " << message << "\n";
    }

    Scenario parseScenario(const std::string &text, const std::string &source, const ReferenceSource &references)
    {
        Parser p(source);
        YAML::Node root;
        try
        {
            root = YAML::Load(text);
        }
        catch (const YAML::Exception &e)
        {
            p.fail(e.mark, "", "not valid YAML or JSON: " + e.msg);
        }
        if (!root.IsMap())
            p.fail(root.Mark(), "", "expected at the top level a mapping with keys name, map, robots, ...");
        p.checkKeys(root, "", {"name", "description", "units", "map", "robot_defaults", "robots", "planner"});
        if (const YAML::Node units = root["units"]; units && !units.IsNull())
        {
            p.expectMap(units, "units");
            p.checkKeys(units, "units", {"angle"});
            if (units["angle"])
            {
                const std::string angle = p.text(units["angle"], "units.angle");
                if (angle != "rad" && angle != "deg")
                    p.fail(units["angle"].Mark(), "units.angle", "expected rad or deg, got '" + angle + "'");
                p.setDegrees(angle == "deg");
            }
        }

        Scenario s;
        s.source = source;
        s.name = root["name"] ? p.text(root["name"], "name") : fileStem(source);
        if (s.name.empty())
            p.fail(root["name"].Mark(), "name", "must not be empty");
        if (root["description"])
            s.description = p.text(root["description"], "description");

        const YAML::Node map = p.required(root, "map", "map");
        p.expectMap(map, "map");
        p.checkKeys(map, "map", {"size", "obstacles"});
        const YAML::Node size = p.required(map, "size", "map.size");
        if (size.IsSequence())
        {
            const auto wh = p.numbers(size, "map.size", 2, "a number or [width, height]");
            s.map.width = wh[0];
            s.map.height = wh[1];
            if (s.map.width <= 0.0 || s.map.height <= 0.0)
                p.fail(size.Mark(), "map.size", "width and height must be positive");
        }
        else
            s.map.width = s.map.height = p.positive(size, "map.size");
        if (s.map.width > maxMapSize || s.map.height > maxMapSize)
            p.fail(size.Mark(), "map.size",
                   "expected at most " + formatNumber(maxMapSize) + " (1000 km), got " +
                       formatNumber(std::max(s.map.width, s.map.height)));
        if (const YAML::Node obstacles = map["obstacles"]; obstacles && !obstacles.IsNull())
        {
            p.expectSequence(obstacles, "map.obstacles", "a list of convex polygons");
            for (std::size_t i = 0; i < obstacles.size(); ++i)
                s.map.obstacles.push_back(parseObstacle(p, obstacles[i], "map.obstacles[" + std::to_string(i) + "]"));
        }

        const RobotDefaults defaults = parseDefaults(p, root["robot_defaults"]);
        const YAML::Node robots = p.required(root, "robots", "robots");
        p.expectSequence(robots, "robots", "a list of robots");
        if (robots.size() == 0)
            p.fail(robots.Mark(), "robots", "at least one robot is needed");
        std::vector<YAML::Node> robotNodes;
        std::set<std::string> ids;
        for (std::size_t i = 0; i < robots.size(); ++i)
        {
            const YAML::Node node = robots[i];
            const std::string field = "robots[" + std::to_string(i) + "]";
            p.expectMap(node, field);
            RobotSpec r;
            r.id = p.text(p.required(node, "id", field + ".id"), field + ".id");
            if (r.id.empty())
                p.fail(node["id"].Mark(), field + ".id", "must not be empty");
            if (!ids.insert(r.id).second)
                p.fail(node["id"].Mark(), field + ".id", "duplicate robot id '" + r.id + "'");
            r.length = node["length"] ? p.positive(node["length"], field + ".length") : defaults.length;
            r.width = node["width"] ? p.positive(node["width"], field + ".width") : defaults.width;
            r.maxSpeed = node["max_speed"] ? p.positive(node["max_speed"], field + ".max_speed") : defaults.maxSpeed;
            r.start = p.pose(p.required(node, "start", field + ".start"), field + ".start");
            r.goal = p.pose(p.required(node, "goal", field + ".goal"), field + ".goal");
            if (const YAML::Node ref = node["reference"]; ref && !ref.IsNull())
                r.reference = parseReference(p, ref, field + ".reference", r);
            if (const YAML::Node computed = node["reference_computed"]; computed && !r.reference.empty())
                r.referenceComputed = p.boolean(computed, field + ".reference_computed");
            // After the required fields, so that "id: missing" is reported before a stray key.
            p.checkKeys(node, field,
                        {"id", "length", "width", "max_speed", "start", "goal", "reference", "reference_computed"});
            s.robots.push_back(std::move(r));
            robotNodes.push_back(node);
        }

        if (const YAML::Node planner = root["planner"]; planner && !planner.IsNull())
        {
            p.expectMap(planner, "planner");
            for (const auto &kv : planner)
            {
                const std::string key = p.text(kv.first, "planner");
                s.planner[key] = plannerValue(p, kv.second, "planner." + key);
                if (const PlannerSettingRange *range = referenceSettingRange(key))
                    if (const std::string wrong = checkPlannerSetting(*range, s.planner[key]); !wrong.empty())
                        p.fail(kv.second.Mark(), "planner." + key, wrong);
            }
        }

        const ObstacleMap checker(s.map);
        checkPoses(p, s, checker, robotNodes);

        if (!references)
        {
            checkSuspicious(p, s, checker, robotNodes); // warnings kept, not said: nothing is planned
            return s; // robots without a reference keep none (enough to draw and validate)
        }
        for (std::size_t i = 0; i < s.robots.size(); ++i)
        {
            RobotSpec &r = s.robots[i];
            if (!r.reference.empty())
                continue;
            std::string why;
            r.reference = references(s, checker, i, why);
            if (r.reference.empty())
                p.fail(robotNodes[i].Mark(), "robots[" + std::to_string(i) + "].reference",
                       "no reference given and " + why);
            r.referenceComputed = true;
        }
        checkHeadings(p, s, robotNodes);
        checkSuspicious(p, s, checker, robotNodes);
        for (const std::string &w : s.warnings)
            warnOnce(w);
        return s;
    }

    Scenario loadScenario(const std::string &path, const ReferenceSource &references)
    {
        std::string text;
        try
        {
            text = readFile(path);
        }
        catch (const std::exception &e)
        {
            throw ScenarioError(path + ": cannot read the scenario file: " + e.what());
        }
        return parseScenario(text, path, references);
    }

    std::string scenarioDirectory()
    {
        namespace fs = std::filesystem;
        // An installed binary (prefix/bin/junction) finds prefix/share/junction/scenarios beside it,
        // wherever the prefix was moved; a build-tree binary has none there and reads the sources.
        std::error_code ec;
        const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
        if (!ec)
        {
            const fs::path installed = exe.parent_path().parent_path() / "share" / "junction" / "scenarios";
            if (fs::is_directory(installed, ec))
                return installed.string();
        }
        if (fs::is_directory(JUNCTION_SCENARIO_SOURCE_DIR, ec))
            return JUNCTION_SCENARIO_SOURCE_DIR;
        return JUNCTION_SCENARIO_INSTALL_DIR;
    }

    std::vector<std::string> scenarioSearchPath()
    {
        std::vector<std::string> dirs;
        if (const char *env = std::getenv("JUNCTION_SCENARIO_PATH"); env)
        {
            std::stringstream list(env);
            for (std::string dir; std::getline(list, dir, ':');)
                if (!dir.empty())
                    dirs.push_back(dir);
        }
        dirs.push_back(scenarioDirectory());
        return dirs;
    }

    namespace
    {
        bool isScenarioFile(const std::filesystem::path &path)
        {
            const std::string ext = path.extension().string();
            return ext == ".yaml" || ext == ".yml" || ext == ".json";
        }

        /** Natural order: "paper-2" before "paper-10". */
        bool naturalLess(const std::string &a, const std::string &b)
        {
            std::size_t i = 0, j = 0;
            while (i < a.size() && j < b.size())
            {
                if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j])))
                {
                    std::size_t ie = i, je = j;
                    while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie])))
                        ++ie;
                    while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je])))
                        ++je;
                    const unsigned long long na = std::stoull(a.substr(i, ie - i));
                    const unsigned long long nb = std::stoull(b.substr(j, je - j));
                    if (na != nb)
                        return na < nb;
                    i = ie;
                    j = je;
                }
                else
                {
                    if (a[i] != b[j])
                        return a[i] < b[j];
                    ++i;
                    ++j;
                }
            }
            return a.size() - i < b.size() - j;
        }

        /** The scenario files of one folder by name (stem), in suite order. */
        std::vector<std::pair<std::string, std::string>> folderFiles(const std::filesystem::path &dir)
        {
            namespace fs = std::filesystem;
            std::vector<std::pair<std::string, std::string>> files;
            std::error_code ec;
            if (!fs::is_directory(dir, ec))
                return files;
            for (const auto &entry : fs::directory_iterator(dir, ec))
                if (entry.is_regular_file() && isScenarioFile(entry.path()))
                    files.emplace_back(entry.path().stem().string(), entry.path().string());
            std::sort(files.begin(), files.end(),
                      [](const auto &a, const auto &b) { return naturalLess(a.first, b.first); });
            std::vector<std::string> order; // suite.txt: one name a line, '#' starts a comment
            if (std::ifstream in(dir / "suite.txt"); in)
                for (std::string line; std::getline(in, line);)
                {
                    line = line.substr(0, line.find('#'));
                    line.erase(0, line.find_first_not_of(" \t\r"));
                    line.erase(line.find_last_not_of(" \t\r") + 1);
                    if (!line.empty())
                        order.push_back(line);
                }
            auto rank = [&](const std::string &name)
            { return static_cast<std::size_t>(std::find(order.begin(), order.end(), name) - order.begin()); };
            std::stable_sort(files.begin(), files.end(),
                             [&](const auto &a, const auto &b) { return rank(a.first) < rank(b.first); });
            return files;
        }

        /** Every named scenario on the search path: the folders of $JUNCTION_SCENARIO_PATH in order,
            then the built-ins; a name found earlier hides the same name further on. */
        std::vector<std::pair<std::string, std::string>> builtinFiles()
        {
            std::vector<std::pair<std::string, std::string>> files;
            std::set<std::string> seen;
            for (const std::string &dir : scenarioSearchPath())
                for (auto &file : folderFiles(dir))
                    if (seen.insert(file.first).second)
                        files.push_back(std::move(file));
            return files;
        }
    } // namespace

    std::vector<std::string> builtinScenarioNames()
    {
        std::vector<std::string> names;
        for (const auto &[name, path] : builtinFiles())
            names.push_back(name);
        return names;
    }

    std::vector<BuiltinScenarioInfo> builtinScenarios()
    {
        std::vector<BuiltinScenarioInfo> infos;
        for (const auto &[stem, path] : builtinFiles())
        {
            BuiltinScenarioInfo info{stem, "", path};
            try
            {
                const YAML::Node root = YAML::LoadFile(path);
                if (root.IsMap() && root["description"] && root["description"].IsScalar())
                    info.description = root["description"].Scalar();
            }
            catch (const YAML::Exception &e)
            {
                info.description = "(unreadable: " + e.msg + ")";
            }
            infos.push_back(std::move(info));
        }
        return infos;
    }

    std::vector<Pose> startPoses(const Scenario &scenario)
    {
        std::vector<Pose> poses;
        for (const RobotSpec &r : scenario.robots)
            poses.push_back(r.start);
        return poses;
    }

    std::vector<Pose> goalPoses(const Scenario &scenario)
    {
        std::vector<Pose> poses;
        for (const RobotSpec &r : scenario.robots)
            poses.push_back(r.goal);
        return poses;
    }

    Scenario resolveScenario(const std::string &nameOrPath, const ReferenceSource &references)
    {
        const std::string file = nameOrPath.substr(0, nameOrPath.find('?'));
        if (file.size() > 4 && file.compare(file.size() - 4, 4, ".xml") == 0)
            return importCommonRoadSpec(nameOrPath); // CommonRoad, converted on the fly

        if (std::filesystem::is_regular_file(nameOrPath))
            return loadScenario(nameOrPath, references);
        const auto files = builtinFiles();
        for (const auto &[name, path] : files)
            if (name == nameOrPath)
                return loadScenario(path, references);
        std::vector<std::string> names;
        std::string known;
        for (const auto &[name, path] : files)
        {
            names.push_back(name);
            known += (known.empty() ? "" : ", ") + name;
        }
        std::string folders;
        for (const auto &dir : scenarioSearchPath())
            folders += (folders.empty() ? "" : ":") + dir;
        const std::string hint = didYouMean(nameOrPath, names);
        throw ScenarioError("'" + nameOrPath + "' is neither a scenario file nor a named scenario" +
                            (hint.empty() ? " (named scenarios in " + folders + ": " +
                                                (known.empty() ? std::string("none") : known) + ")"
                                          : hint));
    }
} // namespace junction::planners
