#include "junction/planners/lattice/LatticeRoadmap.h"

#include "junction/planners/scenario/FootprintSweep.h"
#include "junction/planners/scenario/PlanningError.h"

#include <algorithm>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/reverse_graph.hpp>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace junction::planners
{
    namespace
    {
        Vec2 leftNormal(double heading)
        {
            return {-std::sin(heading), std::cos(heading)};
        }
    } // namespace

    ReferencePath::ReferencePath(std::vector<Vec2> points)
      : points_(std::move(points))
    {
        if (points_.size() < 2)
            throw PlanningError("reference path: needs at least two points");
        cumulative_.reserve(points_.size());
        cumulative_.push_back(0.0);
        for (std::size_t i = 1; i < points_.size(); ++i)
            cumulative_.push_back(cumulative_.back() +
                                  std::hypot(points_[i].x - points_[i - 1].x, points_[i].y - points_[i - 1].y));
        if (!(cumulative_.back() > 0.0))
            throw PlanningError("reference path: zero length");
    }

    std::size_t ReferencePath::segmentAt(double s) const
    {
        // The last segment whose start is <= s and that has a positive length.
        const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
        std::size_t i = it == cumulative_.begin() ? 0 : static_cast<std::size_t>(it - cumulative_.begin()) - 1;
        i = std::min(i, points_.size() - 2);
        while (i > 0 && cumulative_[i + 1] - cumulative_[i] <= 0.0)
            --i;
        while (i + 2 < points_.size() && cumulative_[i + 1] - cumulative_[i] <= 0.0)
            ++i;
        return i;
    }

    Vec2 ReferencePath::point(double s) const
    {
        s = std::clamp(s, 0.0, length());
        const std::size_t i = segmentAt(s);
        const double seg = cumulative_[i + 1] - cumulative_[i];
        const double t = seg > 0.0 ? std::clamp((s - cumulative_[i]) / seg, 0.0, 1.0) : 0.0;
        return {points_[i].x + t * (points_[i + 1].x - points_[i].x),
                points_[i].y + t * (points_[i + 1].y - points_[i].y)};
    }

    double ReferencePath::heading(double s) const
    {
        const std::size_t i = segmentAt(std::clamp(s, 0.0, length()));
        return std::atan2(points_[i + 1].y - points_[i].y, points_[i + 1].x - points_[i].x);
    }

    LatticeRoadmap::LatticeRoadmap(const RobotSpec &robot, const ReferencePath &path, double base, double height,
                                   const ObstacleMap &map, double maxStep)
    {
        if (!(base > 0.0) || !(height > 0.0) || !(maxStep > 0.0))
            throw PlanningError("lattice of robot " + robot.id + ": base, height and maxStep must be positive");
        const double reach = halfDiagonal(robot.length, robot.width);
        pathLength_ = path.length();
        // R = 1 + ceil(L / b); the tolerance keeps L / b = 3 from becoming 4 by rounding. Bounded
        // before the cast (and before any vertex is made): 3 R vertices with their edges.
        const double wanted = std::max(1.0, std::ceil(pathLength_ / base - 1e-9));
        if (!(wanted < static_cast<double>(maxLatticePoints)))
        {
            std::ostringstream msg;
            msg << "lattice of robot " << robot.id << ": base " << base << " on a reference of " << pathLength_
                << " m would make " << std::fixed << std::setprecision(0) << wanted + 1.0
                << " points, more than the bound of " << maxLatticePoints
                << "; use a larger base (the lattice problem's b_min)";
            throw PlanningError(msg.str());
        }
        const int segments = static_cast<int>(wanted);
        points_ = segments + 1;
        spacing_ = pathLength_ / segments;

        auto stationPose = [&](double arc, double offset)
        {
            const Vec2 p = path.point(arc);
            const double heading = path.heading(arc);
            const Vec2 n = leftNormal(heading);
            return Pose{p.x + offset * n.x, p.y + offset * n.y, heading};
        };
        // Vertex ids by row and index; empty when the point is not valid on the map.
        std::vector<std::optional<LatticeVertexId>> on(points_), above(segments), below(segments);
        std::vector<double> clearance; // of each added vertex's footprint
        auto addVertex = [&](LatticeRow row, int j, double arc, const Pose &pose) -> std::optional<LatticeVertexId>
        {
            if (!map.isValid(robot.footprint(pose)))
            {
                ++droppedVertices_;
                return std::nullopt;
            }
            const int station = row == LatticeRow::On ? 2 * j : 2 * j + 1;
            clearance.push_back(map.clearance(robot.footprint(pose)));
            return boost::add_vertex(LatticeVertex{pose, row, j, arc, station}, graph_);
        };
        for (int j = 0; j < points_; ++j)
        {
            const double arc = j * spacing_;
            const Pose pose = j == 0 ? robot.start : j == segments ? robot.goal : stationPose(arc, 0.0);
            on[j] = addVertex(LatticeRow::On, j, arc, pose);
            if ((j == 0 || j == segments) && !on[j])
                throw PlanningError("lattice of robot " + robot.id + ": its " + (j == 0 ? "start" : "goal") +
                                    " pose is not valid on the map");
            if (j == segments)
                break;
            const double mid = (j + 0.5) * spacing_;
            above[j] = addVertex(LatticeRow::Above, j, mid, stationPose(mid, height));
            below[j] = addVertex(LatticeRow::Below, j, mid, stationPose(mid, -height));
        }
        start_ = *on.front();
        goal_ = *on.back();

        std::size_t nextId = 0;
        auto addEdge =
            [&](const std::optional<LatticeVertexId> &u, const std::optional<LatticeVertexId> &v, LatticeEdgeKind kind)
        {
            if (!u || !v)
                return;
            const Pose &from = graph_[*u].pose;
            const Pose &to = graph_[*v].pose;
            // Every instant t is within t*D of the start footprint and (1-t)*D of the end one.
            const bool clear = clearance[*u] + clearance[*v] > displacementBound(from, to, reach);
            if (!clear && !motionValidOnMap(map, {from, to, robot.length, robot.width}, maxStep))
                return;
            boost::add_edge(*u, *v, LatticeEdge{kind, std::hypot(to.x - from.x, to.y - from.y), nextId++}, graph_);
        };
        using K = LatticeEdgeKind;
        for (int j = 0; j < segments; ++j)
        {
            const bool hasNext = j + 1 < segments; // p^{j+1} and r^{j+1} exist
            addEdge(on[j], on[j + 1], K::OnOn);
            addEdge(on[j], above[j], K::OnAbove);
            addEdge(on[j], below[j], K::OnBelow);
            addEdge(above[j], on[j + 1], K::AboveOn);
            addEdge(below[j], on[j + 1], K::BelowOn);
            if (hasNext)
            {
                addEdge(above[j], above[j + 1], K::AboveAbove);
                addEdge(below[j], below[j + 1], K::BelowBelow);
                addEdge(on[j], above[j + 1], K::OnAboveNext);
                addEdge(on[j], below[j + 1], K::OnBelowNext);
            }
        }
        // Edges whose end vertex was dropped count as dropped too.
        const std::size_t possible = 5 * std::size_t(segments) + 4 * std::size_t(segments - 1);
        droppedEdges_ = possible - nextId;
        computeCostToGo();
    }

    void LatticeRoadmap::computeCostToGo()
    {
        const auto reversed = boost::make_reverse_graph(graph_);
        costToGo_.assign(numVertices(), unreachable);
        boost::dijkstra_shortest_paths(reversed, goal_,
                                       boost::weight_map(boost::get(&LatticeEdge::length, reversed))
                                           .distance_map(boost::make_iterator_property_map(
                                               costToGo_.begin(), boost::get(boost::vertex_index, reversed)))
                                           .distance_inf(unreachable));
    }
} // namespace junction::planners
