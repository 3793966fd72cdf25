// A grid of four-way crosses as a scenario file. The geometry follows the built-in suite's
// (docs/scenarios.md): 12-wide roads, lane centres 3 right of the road centre, right turns of radius
// 3 and left turns of radius 9 around the block corners, queues 4 apart with the first front 0.4
// before the box, goal slots 4 apart from the map edge.

#include "junction/planners/scenario/GridScenario.h"

#include "junction/framework/Rng.h"
#include "junction/planners/scenario/Geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <vector>

namespace junction::planners
{
    namespace
    {
        constexpr double spacing = 60.0; // between neighbouring crosses
        constexpr double margin = 55.0;  // from a map edge to the nearest road centreline
        constexpr double halfRoad = 6.0; // the box of a cross is 12 x 12
        constexpr double laneOffset = 3.0;
        constexpr double slot = 4.0;      // robot length 3.2 + a 0.8 gap
        constexpr double firstSlot = 2.0; // centre of the first queued robot before the box (front 0.4 before)
        constexpr int slotsPerLane = 12;  // (margin - halfRoad - firstSlot - 1.6) / slot, rounded up
        constexpr double leftRadius = 9.0;
        constexpr double rightRadius = 3.0;
        constexpr double arcStep = 0.5;
        constexpr int maxRoads = 8;

        /** Directions of travel, counter-clockwise from east. */
        enum Direction
        {
            east = 0,
            north = 1,
            west = 2,
            south = 3
        };

        bool horizontal(int d)
        {
            return d == east || d == west;
        }

        Vec2 unit(int d)
        {
            static constexpr std::array<Vec2, 4> u = {Vec2{1, 0}, Vec2{0, 1}, Vec2{-1, 0}, Vec2{0, -1}};
            return u[static_cast<std::size_t>(d)];
        }

        double heading(int d)
        {
            return normalizeAngle(d * std::numbers::pi / 2);
        }

        /** A lane: travel direction and road index (row for horizontal travel, column for vertical). */
        struct Lane
        {
            int direction = east;
            int road = 0;
        };

        struct Grid
        {
            int rows, cols;
            double width() const
            {
                return 2 * margin + spacing * (cols - 1);
            }
            double height() const
            {
                return 2 * margin + spacing * (rows - 1);
            }
            static double centre(int k)
            {
                return margin + spacing * k;
            }
            /** The fixed coordinate of a lane's centreline (y for horizontal travel, x for vertical). */
            static double laneCoordinate(const Lane &l)
            {
                const double c = centre(l.road);
                switch (l.direction)
                {
                case east:
                    return c - laneOffset;
                case west:
                    return c + laneOffset;
                case north:
                    return c + laneOffset;
                default:
                    return c - laneOffset;
                }
            }
            Vec2 at(const Lane &l, double along) const
            {
                const double fixed = laneCoordinate(l);
                return horizontal(l.direction) ? Vec2{along, fixed} : Vec2{fixed, along};
            }
            /** Queue slot s on an entry lane, counted back from the first box. */
            Vec2 queueSlot(const Lane &l, int s) const
            {
                const double back = firstSlot + slot * s;
                switch (l.direction)
                {
                case east:
                    return at(l, centre(0) - halfRoad - back);
                case west:
                    return at(l, centre(cols - 1) + halfRoad + back);
                case north:
                    return at(l, centre(0) - halfRoad - back);
                default:
                    return at(l, centre(rows - 1) + halfRoad + back);
                }
            }
            /** Goal slot g on an exit lane, counted in from the map edge. */
            Vec2 goalSlot(const Lane &l, int g) const
            {
                const double in = firstSlot + slot * g;
                switch (l.direction)
                {
                case east:
                    return at(l, width() - in);
                case west:
                    return at(l, in);
                case north:
                    return at(l, height() - in);
                default:
                    return at(l, in);
                }
            }
            /** Where two perpendicular lanes' centrelines meet. */
            static Vec2 meet(const Lane &a, const Lane &b)
            {
                const Lane &h = horizontal(a.direction) ? a : b;
                const Lane &v = horizontal(a.direction) ? b : a;
                return {laneCoordinate(v), laneCoordinate(h)};
            }
            int roads(int direction) const
            {
                return horizontal(direction) ? rows : cols;
            }
        };

        /** Appends the arc that rounds corner p1 between the lanes arriving from p0 and leaving to p2
            (tangent points included, at most arcStep apart). */
        void appendArc(std::vector<Vec2> &out, Vec2 p1, int in, int outDirection, double radius)
        {
            const Vec2 u0 = unit(in), u1 = unit(outDirection);
            const double side = u0.x * u1.y - u0.y * u1.x; // +1 left turn, -1 right turn
            const Vec2 t0{p1.x - radius * u0.x, p1.y - radius * u0.y};
            const Vec2 centre{t0.x - side * radius * u0.y, t0.y + side * radius * u0.x};
            const double start = std::atan2(t0.y - centre.y, t0.x - centre.x);
            const double turn = side * std::numbers::pi / 2;
            const int n = static_cast<int>(std::ceil(radius * std::numbers::pi / 2 / arcStep));
            for (int k = 0; k <= n; ++k)
            {
                const double a = start + turn * k / n;
                out.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
            }
        }

        struct Robot
        {
            Vec2 start, goal;
            int startDirection, goalDirection;
            std::vector<Vec2> reference;
        };

        /** A fixed-point number without trailing zeros ("52.9868", "3", "0"). */
        std::string trimmed(double v, int decimals)
        {
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
            std::string s = buffer;
            s.erase(s.find_last_not_of('0') + 1);
            if (s.back() == '.')
                s.pop_back();
            return s == "-0" ? "0" : s;
        }

        std::string number(double v)
        {
            return trimmed(v, 4);
        }

        std::string angle(double theta)
        {
            return trimmed(theta, 6);
        }

        std::string points(const std::vector<Vec2> &ps)
        {
            std::string s = "[";
            for (std::size_t i = 0; i < ps.size(); ++i)
                s += (i ? ", [" : "[") + number(ps[i].x) + ", " + number(ps[i].y) + "]";
            return s + "]";
        }

        std::string rectangle(double x0, double y0, double x1, double y1)
        {
            return points({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
        }

        void checkRange(const char *option, long long value, long long lo, long long hi)
        {
            if (value < lo || value > hi)
                throw GridOptionsError(std::string(option) + ": must be between " + std::to_string(lo) + " and " +
                                       std::to_string(hi) + ", got " + std::to_string(value));
        }
    } // namespace

    int gridCapacity(int rows, int cols)
    {
        return 2 * (rows + cols) * slotsPerLane;
    }

    std::string gridScenarioText(const GridOptions &options)
    {
        checkRange("rows", options.rows, 1, maxRoads);
        checkRange("cols", options.cols, 1, maxRoads);
        checkRange("robots", options.robots, 1, gridCapacity(options.rows, options.cols));
        const Grid grid{options.rows, options.cols};

        // Entries in turn around the map (west, south, east, north side), so that few robots spread.
        std::vector<Lane> entries;
        for (int k = 0; k < std::max(grid.rows, grid.cols); ++k)
            for (int d : {east, north, west, south})
                if (k < grid.roads(d))
                    entries.push_back({d, k});
        std::vector<Lane> exits;
        for (int d : {east, north, west, south})
            for (int k = 0; k < grid.roads(d); ++k)
                exits.push_back({d, k});
        std::vector<int> goalsTaken(exits.size(), 0);

        Rng rng(options.seed);
        std::vector<Robot> robots;
        int straight = 0, left = 0, right = 0, twoTurns = 0;
        for (int i = 0; i < options.robots; ++i)
        {
            const Lane entry = entries[static_cast<std::size_t>(i) % entries.size()];
            const int queued = i / static_cast<int>(entries.size());
            // Any exit with a free slot on another side than the robot's own (no U-turns).
            std::vector<std::size_t> open;
            for (std::size_t e = 0; e < exits.size(); ++e)
                if (exits[e].direction != (entry.direction + 2) % 4 && goalsTaken[e] < slotsPerLane)
                    open.push_back(e);
            if (open.empty())
                throw GridOptionsError("robots: no free goal slot left for robot " + std::to_string(i + 1) + " of " +
                                       std::to_string(options.robots) + "; use fewer robots or a larger grid");
            const std::size_t e = open[rng.index(open.size())];
            const Lane exit = exits[e];

            std::vector<Lane> lanes = {entry};
            if (exit.direction == entry.direction && exit.road != entry.road)
            {
                // Two turns: over to the exit road along a random crossing road.
                const bool up = exit.road > entry.road;
                const int across = horizontal(entry.direction) ? (up ? north : south) : (up ? east : west);
                const int crossing = static_cast<int>(rng.index(static_cast<std::uint64_t>(grid.roads(across))));
                lanes.push_back({across, crossing});
            }
            if (exit.direction != entry.direction || exit.road != entry.road)
                lanes.push_back(exit);

            Robot r;
            r.start = grid.queueSlot(entry, queued);
            r.goal = grid.goalSlot(exit, goalsTaken[e]++);
            r.startDirection = entry.direction;
            r.goalDirection = exit.direction;
            r.reference.push_back(r.start);
            for (std::size_t k = 0; k + 1 < lanes.size(); ++k)
            {
                const Vec2 u0 = unit(lanes[k].direction), u1 = unit(lanes[k + 1].direction);
                const bool isLeft = u0.x * u1.y - u0.y * u1.x > 0;
                appendArc(r.reference, Grid::meet(lanes[k], lanes[k + 1]), lanes[k].direction, lanes[k + 1].direction,
                          isLeft ? leftRadius : rightRadius);
                if (lanes.size() == 2)
                    (isLeft ? left : right)++;
            }
            r.reference.push_back(r.goal);
            if (lanes.size() == 1)
                ++straight;
            if (lanes.size() == 3)
                ++twoTurns;
            robots.push_back(std::move(r));
        }

        std::string name = options.name;
        if (name.empty())
        {
            name = "grid-" + std::to_string(grid.rows) + "x" + std::to_string(grid.cols) + "-" +
                   std::to_string(options.robots);
            if (options.seed != 1)
                name += "-s" + std::to_string(options.seed);
        }
        std::ostringstream out;
        out << "# Written by `junction generate grid --rows " << grid.rows << " --cols " << grid.cols << " --robots "
            << options.robots << " --seed " << options.seed << "`.\n";
        out << "name: " << name << "\n";
        out << "description: \"grid of " << grid.rows << " x " << grid.cols << " four-way crosses, "
            << number(grid.width()) << " x " << number(grid.height()) << " map, " << options.robots << " robots ("
            << straight << " straight, " << left << " left, " << right << " right, " << twoTurns
            << " with two turns), seed " << options.seed << "\"\n";
        out << "map:\n  size: [" << number(grid.width()) << ", " << number(grid.height()) << "]\n  obstacles:\n";
        // The blocks between the roads (and between the outer roads and the map edges).
        std::vector<double> xs = {0.0}, ys = {0.0};
        for (int c = 0; c < grid.cols; ++c)
            xs.insert(xs.end(), {Grid::centre(c) - halfRoad, Grid::centre(c) + halfRoad});
        for (int r = 0; r < grid.rows; ++r)
            ys.insert(ys.end(), {Grid::centre(r) - halfRoad, Grid::centre(r) + halfRoad});
        xs.push_back(grid.width());
        ys.push_back(grid.height());
        for (std::size_t j = 0; j + 1 < ys.size(); j += 2)
            for (std::size_t i = 0; i + 1 < xs.size(); i += 2)
                out << "    - " << rectangle(xs[i], ys[j], xs[i + 1], ys[j + 1]) << "\n";
        out << "robot_defaults: {length: 3.2, width: 0.8, max_speed: 1.0}\nrobots:\n";
        for (std::size_t i = 0; i < robots.size(); ++i)
        {
            const Robot &r = robots[i];
            out << "  - id: r" << i + 1 << "\n";
            out << "    start: [" << number(r.start.x) << ", " << number(r.start.y) << ", "
                << angle(heading(r.startDirection)) << "]\n";
            out << "    goal: [" << number(r.goal.x) << ", " << number(r.goal.y) << ", "
                << angle(heading(r.goalDirection)) << "]\n";
            out << "    reference: " << points(r.reference) << "\n";
        }
        return out.str();
    }
} // namespace junction::planners
