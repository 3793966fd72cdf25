// CommonRoad import: lanelets and one intersection element -> a scenario (docs/scenarios.md
// "From CommonRoad"). The map model has convex obstacles only, so the drivable area (the union of
// the lanelet polygons) is kept as its complement: the grid cells that no lanelet touches, merged
// into rectangles.

#include "junction/planners/scenario/CommonRoad.h"

#include "junction/framework/Rng.h"
#include "junction/planners/scenario/ScenarioJson.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <pugixml.hpp>
#include <set>
#include <sstream>

namespace junction::planners
{
    namespace
    {
        struct Lanelet
        {
            std::string id;
            std::vector<Vec2> left, right, centre;
            std::vector<std::string> successors, predecessors;
            Polygon outline; // left bound, then the right bound backwards
        };

        struct Movement
        {
            std::string incoming; // the incoming lanelet: the robot's queue lane
            std::string kind;     // left, straight, right
            std::string outgoing; // the last lanelet of the route: where the goal is
            std::vector<Vec2> route;
            double stop = 0.0; // arc length of the route where the incoming lanelet ends
        };

        /** Length of lane kept before the stop line and after the junction (m). */
        constexpr double kApproach = 30.0;
        constexpr double kExit = 20.0;
        constexpr double kRobotLength = 3.2;
        constexpr double kRobotWidth = 0.8;
        constexpr double kGap = 1.6; // between queued robots

        [[noreturn]] void fail(const std::string &file, const std::string &element, const std::string &why)
        {
            throw ScenarioError(file + ": " + element + ": " + why);
        }

        double length(const std::vector<Vec2> &p)
        {
            double total = 0.0;
            for (std::size_t i = 1; i < p.size(); ++i)
                total += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
            return total;
        }

        /** The point at arc length s, and the direction there. */
        Pose at(const std::vector<Vec2> &p, double s)
        {
            for (std::size_t i = 1; i < p.size(); ++i)
            {
                const double d = std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
                if (s <= d || i + 1 == p.size())
                {
                    const double t = d > 0.0 ? std::clamp(s / d, 0.0, 1.0) : 0.0;
                    return {p[i - 1].x + t * (p[i].x - p[i - 1].x), p[i - 1].y + t * (p[i].y - p[i - 1].y),
                            std::atan2(p[i].y - p[i - 1].y, p[i].x - p[i - 1].x)};
                }
                s -= d;
            }
            return {p.front().x, p.front().y, 0.0};
        }

        /** The part of a polyline between arc lengths a < b. */
        std::vector<Vec2> slice(const std::vector<Vec2> &p, double a, double b)
        {
            std::vector<Vec2> out;
            const Pose first = at(p, a);
            out.push_back({first.x, first.y});
            double s = 0.0;
            for (std::size_t i = 1; i < p.size(); ++i)
            {
                s += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
                if (s > a + 1e-6 && s < b - 1e-6)
                    out.push_back(p[i]);
            }
            const Pose last = at(p, b);
            out.push_back({last.x, last.y});
            return out;
        }

        void append(std::vector<Vec2> &to, const std::vector<Vec2> &points)
        {
            for (const Vec2 &q : points)
                if (to.empty() || std::hypot(to.back().x - q.x, to.back().y - q.y) > 1e-6)
                    to.push_back(q);
        }

        std::vector<Vec2> bound(const std::string &file, const pugi::xml_node &lanelet, const char *side)
        {
            const pugi::xml_node node = lanelet.child(side);
            const std::string where = std::string("lanelet ") + lanelet.attribute("id").value() + " " + side;
            if (!node)
                fail(file, where, "missing");
            std::vector<Vec2> points;
            for (const pugi::xml_node p : node.children("point"))
            {
                const pugi::xml_node x = p.child("x"), y = p.child("y");
                if (!x || !y)
                    fail(file, where, "a point without <x> and <y>");
                points.push_back({x.text().as_double(), y.text().as_double()});
                if (!std::isfinite(points.back().x) || !std::isfinite(points.back().y))
                    fail(file, where, "a point that is not a finite number");
            }
            if (points.size() < 2)
                fail(file, where, "needs at least 2 points, has " + std::to_string(points.size()));
            return points;
        }

        std::map<std::string, Lanelet> readLanelets(const std::string &file, const pugi::xml_node &root)
        {
            std::map<std::string, Lanelet> lanelets;
            for (const pugi::xml_node node : root.children("lanelet"))
            {
                Lanelet l;
                l.id = node.attribute("id").value();
                if (l.id.empty())
                    fail(file, "lanelet", "without an id attribute");
                l.left = bound(file, node, "leftBound");
                l.right = bound(file, node, "rightBound");
                if (l.left.size() != l.right.size())
                    fail(file, "lanelet " + l.id,
                         "leftBound has " + std::to_string(l.left.size()) + " points, rightBound " +
                             std::to_string(l.right.size()) + " (they must pair up)");
                for (std::size_t i = 0; i < l.left.size(); ++i)
                    l.centre.push_back({0.5 * (l.left[i].x + l.right[i].x), 0.5 * (l.left[i].y + l.right[i].y)});
                for (const pugi::xml_node s : node.children("successor"))
                    l.successors.push_back(s.attribute("ref").value());
                for (const pugi::xml_node s : node.children("predecessor"))
                    l.predecessors.push_back(s.attribute("ref").value());
                l.outline = l.left;
                l.outline.insert(l.outline.end(), l.right.rbegin(), l.right.rend());
                if (!lanelets.emplace(l.id, l).second)
                    fail(file, "lanelet " + l.id, "the id is used twice");
            }
            if (lanelets.empty())
                fail(file, "commonRoad", "no <lanelet> elements");
            return lanelets;
        }

        const Lanelet &lanelet(const std::string &file, const std::map<std::string, Lanelet> &all,
                               const std::string &id, const std::string &element)
        {
            const auto it = all.find(id);
            if (it == all.end())
                fail(file, element, "refers to lanelet " + id + ", which the file does not have");
            return it->second;
        }

        /** The route of a movement: kApproach before the incoming lanelet's end (along its
            predecessors), the connecting lanelet, and kExit after it (along its successors). */
        Movement route(const std::string &file, const std::map<std::string, Lanelet> &all, const std::string &incoming,
                       const std::string &kind, const std::string &connecting)
        {
            Movement m{incoming, kind, connecting, {}, 0.0};
            std::vector<Vec2> before = lanelet(file, all, incoming, "incomingLanelet").centre;
            std::set<std::string> seen{incoming, connecting};
            for (std::string id = incoming; length(before) < kApproach;)
            {
                const Lanelet &l = all.at(id);
                if (l.predecessors.empty() || !all.count(l.predecessors.front()) ||
                    !seen.insert(l.predecessors.front()).second)
                    break;
                id = l.predecessors.front();
                std::vector<Vec2> longer = all.at(id).centre;
                append(longer, before);
                before = longer;
            }
            const double total = length(before);
            before = slice(before, std::max(0.0, total - kApproach), total);
            m.stop = length(before);
            m.route = before;
            append(m.route, lanelet(file, all, connecting, "successors" + kind).centre);
            std::vector<Vec2> after;
            for (std::string id = connecting; length(after) < kExit;)
            {
                const Lanelet &l = all.at(id);
                if (l.successors.empty() || !all.count(l.successors.front()) ||
                    !seen.insert(l.successors.front()).second)
                    break;
                id = l.successors.front();
                m.outgoing = id;
                append(after, all.at(id).centre);
            }
            if (!after.empty())
                append(m.route, slice(after, 0.0, std::min(kExit, length(after))));
            return m;
        }

        bool inside(const Polygon &poly, Vec2 q)
        {
            bool in = false;
            for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
                if ((poly[i].y > q.y) != (poly[j].y > q.y) &&
                    q.x < (poly[j].x - poly[i].x) * (q.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
                    in = !in;
            return in;
        }

        /** The cells no lanelet touches (sampled at corners, edge midpoints and centre), merged
            into rectangles: first along rows, then equal runs of consecutive rows. */
        std::vector<Polygon> complement(const std::map<std::string, Lanelet> &all, Vec2 origin, double width,
                                        double height, double cell)
        {
            const auto nx = static_cast<std::size_t>(std::ceil(width / cell));
            const auto ny = static_cast<std::size_t>(std::ceil(height / cell));
            const std::size_t sx = 2 * nx + 1, sy = 2 * ny + 1; // samples at half-cell steps
            std::vector<char> road(sx * sy, 0);
            for (const auto &[id, l] : all)
            {
                double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
                for (const Vec2 &p : l.outline)
                {
                    x0 = std::min(x0, p.x - origin.x), x1 = std::max(x1, p.x - origin.x);
                    y0 = std::min(y0, p.y - origin.y), y1 = std::max(y1, p.y - origin.y);
                }
                const double half = cell / 2.0;
                // Clamped before the cast: a lanelet far off the routes' box must not overflow a long.
                auto sample = [](double v, std::size_t n)
                { return static_cast<long>(std::clamp(v, -1.0, static_cast<double>(n))); };
                const long i0 = std::max(0L, sample(std::floor(x0 / half), sx));
                const long i1 = std::min(static_cast<long>(sx) - 1, sample(std::ceil(x1 / half), sx));
                const long j0 = std::max(0L, sample(std::floor(y0 / half), sy));
                const long j1 = std::min(static_cast<long>(sy) - 1, sample(std::ceil(y1 / half), sy));
                for (long j = j0; j <= j1; ++j)
                    for (long i = i0; i <= i1; ++i)
                    {
                        char &r = road[std::size_t(j) * sx + std::size_t(i)];
                        if (!r && inside(l.outline, {origin.x + double(i) * half, origin.y + double(j) * half}))
                            r = 1;
                    }
            }
            auto blocked = [&](std::size_t cx, std::size_t cy)
            {
                for (std::size_t dj = 0; dj <= 2; ++dj)
                    for (std::size_t di = 0; di <= 2; ++di)
                        if (road[(2 * cy + dj) * sx + 2 * cx + di])
                            return false;
                return true;
            };
            struct Run
            {
                std::size_t x0, x1, y0, y1; // cells [x0, x1) x [y0, y1)
            };
            std::vector<Run> done, open;
            for (std::size_t cy = 0; cy < ny; ++cy)
            {
                std::vector<Run> row;
                for (std::size_t cx = 0; cx < nx;)
                {
                    if (!blocked(cx, cy))
                    {
                        ++cx;
                        continue;
                    }
                    std::size_t end = cx;
                    while (end < nx && blocked(end, cy))
                        ++end;
                    row.push_back({cx, end, cy, cy + 1});
                    cx = end;
                }
                std::vector<Run> next;
                for (Run r : row)
                {
                    const auto same = std::find_if(open.begin(), open.end(),
                                                   [&](const Run &o) { return o.x0 == r.x0 && o.x1 == r.x1; });
                    if (same != open.end())
                    {
                        r.y0 = same->y0;
                        open.erase(same);
                    }
                    next.push_back(r);
                }
                done.insert(done.end(), open.begin(), open.end());
                open = std::move(next);
            }
            done.insert(done.end(), open.begin(), open.end());
            std::vector<Polygon> obstacles;
            for (const Run &r : done)
            {
                const double x0 = double(r.x0) * cell, x1 = std::min(width, double(r.x1) * cell);
                const double y0 = double(r.y0) * cell, y1 = std::min(height, double(r.y1) * cell);
                obstacles.push_back({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
            }
            return obstacles;
        }

        std::string format(double v)
        {
            std::ostringstream out;
            out << v;
            return out.str();
        }
    } // namespace

    Scenario importCommonRoad(const std::string &file, const CommonRoadImport &options)
    {
        pugi::xml_document doc;
        const pugi::xml_parse_result parsed = doc.load_file(file.c_str());
        if (!parsed)
            fail(file, "document",
                 std::string("not readable XML: ") + parsed.description() + " at byte " +
                     std::to_string(parsed.offset));
        const pugi::xml_node root = doc.child("commonRoad");
        if (!root)
            fail(file, "document", "the root element is not <commonRoad>");
        if (options.robots == 0)
            fail(file, "import", "at least one robot is needed");
        const std::map<std::string, Lanelet> all = readLanelets(file, root);

        std::vector<std::string> kinds = options.movements;
        if (kinds.empty())
            kinds = {"left", "straight", "right"};
        for (const std::string &k : kinds)
            if (k != "left" && k != "straight" && k != "right")
                fail(file, "import", "unknown movement '" + k + "'; expected left, straight or right");

        // The intersection with the most movements of the kinds asked for.
        std::vector<Movement> movements;
        std::string intersectionId;
        for (const pugi::xml_node node : root.children("intersection"))
        {
            std::vector<Movement> found;
            for (const pugi::xml_node incoming : node.children("incoming"))
                for (const pugi::xml_node in : incoming.children("incomingLanelet"))
                    for (const std::string &kind : kinds)
                    {
                        std::string tag = "successors" + kind;
                        tag[10] = char(std::toupper(static_cast<unsigned char>(tag[10])));
                        for (const pugi::xml_node s : incoming.children(tag.c_str()))
                            found.push_back(
                                route(file, all, in.attribute("ref").value(), tag, s.attribute("ref").value()));
                    }
            if (found.size() > movements.size())
            {
                movements = std::move(found);
                intersectionId = node.attribute("id").value();
            }
        }
        if (intersectionId.empty())
            fail(file, "commonRoad",
                 "no <intersection> element with incomings and successors (format 2018a files have none); "
                 "Junction needs one to know the movements");
        for (Movement &m : movements)
            m.kind = m.kind.substr(10), m.kind[0] = char(std::tolower(static_cast<unsigned char>(m.kind[0])));

        // Deterministic by seed: movements shuffled, then taken round robin over the incoming lanes.
        Rng rng(options.seed);
        for (std::size_t i = movements.size(); i > 1; --i)
            std::swap(movements[i - 1], movements[std::min(i - 1, std::size_t(rng.uniform() * double(i)))]);
        std::vector<std::string> lanes;
        for (const Movement &m : movements)
            if (std::find(lanes.begin(), lanes.end(), m.incoming) == lanes.end())
                lanes.push_back(m.incoming);
        const double spacing = kRobotLength + kGap;
        std::map<std::string, std::size_t> queue, goals, used;
        std::vector<const Movement *> chosen;
        std::set<std::string> outgoingUsed;
        for (std::size_t round = 0; chosen.size() < options.robots; ++round)
        {
            const std::size_t placed = chosen.size();
            for (const std::string &lane : lanes)
            {
                if (chosen.size() == options.robots)
                    break;
                // Each movement once a round; one to an outgoing lane no robot has yet first.
                const Movement *pick = nullptr;
                for (const Movement &m : movements)
                    if (m.incoming == lane && used[m.incoming + m.outgoing + m.kind] <= round &&
                        (pick == nullptr || (outgoingUsed.count(pick->outgoing) && !outgoingUsed.count(m.outgoing))))
                        pick = &m;
                if (pick == nullptr)
                    continue;
                const double startAt = pick->stop - kRobotLength / 2.0 - 0.5 - double(queue[lane]) * spacing;
                if (startAt < kRobotLength / 2.0)
                    continue; // the queue does not fit on this lane
                ++queue[lane];
                ++used[pick->incoming + pick->outgoing + pick->kind];
                outgoingUsed.insert(pick->outgoing);
                chosen.push_back(pick);
            }
            if (chosen.size() == placed)
                break; // a round that places no robot: the queues are full, later rounds would loop
        }
        if (chosen.size() < options.robots)
            fail(file, "intersection " + intersectionId,
                 "room for " + std::to_string(chosen.size()) + " robots in queues on its incoming lanes, " +
                     std::to_string(options.robots) + " asked for");

        // Map: the routes' box with a margin, moved to the origin.
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (const Movement &m : movements)
            for (const Vec2 &p : m.route)
                x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
        constexpr double margin = 6.0;
        const Vec2 origin{x0 - margin, y0 - margin};
        Scenario s;
        s.name = std::filesystem::path(file).stem().string() + "-" + std::to_string(options.robots);
        s.description = "CommonRoad " + std::filesystem::path(file).filename().string() + ", intersection " +
                        intersectionId + ", " + std::to_string(options.robots) + " robots, seed " +
                        std::to_string(options.seed) + " (origin moved by " + format(-origin.x) + ", " +
                        format(-origin.y) + ")";
        s.map.width = std::ceil(x1 - x0 + 2 * margin);
        s.map.height = std::ceil(y1 - y0 + 2 * margin);
        // The obstacles are the map's cells off the lanes: bound their number before allocating them.
        constexpr double maxCells = 1e7;
        if (!(s.map.width / options.cell * (s.map.height / options.cell) <= maxCells))
            fail(file, "import",
                 "the routes of intersection " + intersectionId + " span " + format(s.map.width) + " x " +
                     format(s.map.height) + " m, more than " + format(maxCells) + " cells of " + format(options.cell) +
                     " m; is it one intersection?");
        s.map.obstacles = complement(all, origin, s.map.width, s.map.height, options.cell);

        queue.clear();
        for (std::size_t k = 0; k < chosen.size(); ++k)
        {
            const Movement &m = *chosen[k];
            std::vector<Vec2> route;
            for (const Vec2 &p : m.route)
                route.push_back({p.x - origin.x, p.y - origin.y});
            const double total = length(route);
            const double startAt = m.stop - kRobotLength / 2.0 - 0.5 - double(queue[m.incoming]++) * spacing;
            const double goalAt = total - kRobotLength / 2.0 - 0.5 - double(goals[m.outgoing]++) * spacing;
            if (goalAt <= m.stop + kRobotLength)
                fail(file, "lanelet " + m.outgoing, "too short for the goals of the robots that leave by it");
            RobotSpec r;
            r.id = "r" + std::to_string(k + 1) + "-" + m.kind;
            r.length = kRobotLength;
            r.width = kRobotWidth;
            r.start = at(route, startAt);
            r.goal = at(route, goalAt);
            r.reference = slice(route, startAt, goalAt);
            s.robots.push_back(std::move(r));
        }
        // Through the loader, so the imported scenario passes the checks of every scenario file. The
        // description quotes the file's intersection id and name, which need not be UTF-8 (pugixml
        // passes bytes through): replaced, not thrown on (found by fuzz_commonroad).
        return parseScenario(scenarioToJson(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), file);
    }

    Scenario importCommonRoadSpec(const std::string &spec)
    {
        const auto q = spec.find('?');
        const std::string file = spec.substr(0, q);
        CommonRoadImport options;
        if (q != std::string::npos)
        {
            std::stringstream items(spec.substr(q + 1));
            for (std::string item; std::getline(items, item, '&');)
            {
                const auto eq = item.find('=');
                const std::string key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
                try
                {
                    if (key == "robots")
                        options.robots = std::stoul(value);
                    else if (key == "seed")
                        options.seed = std::stoull(value);
                    else if (key == "movements")
                    {
                        std::stringstream kinds(value);
                        for (std::string k; std::getline(kinds, k, '+');)
                            options.movements.push_back(k);
                    }
                    else
                        throw ScenarioError(spec + ": unknown import option '" + key +
                                            "'; expected robots, seed or movements");
                }
                catch (const std::logic_error &)
                {
                    throw ScenarioError(spec + ": import option " + key + ": expected a number, got '" + value + "'");
                }
            }
        }
        return importCommonRoad(file, options);
    }
} // namespace junction::planners
