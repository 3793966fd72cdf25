#pragma once
// The triangular lattice roadmap G_i of one robot around its reference path (Parque, Eqs. 2-5;
// reading documented in docs/planning.md).

#include "junction/planners/scenario/Geometry.h"
#include "junction/planners/scenario/ObstacleMap.h"
#include "junction/planners/scenario/Scenario.h"

#include <boost/graph/adjacency_list.hpp>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace junction::planners
{
    /** A polyline parameterized by arc length. */
    class ReferencePath
    {
    public:
        /** Throws PlanningError for fewer than two points or a zero length. */
        explicit ReferencePath(std::vector<Vec2> points);

        double length() const
        {
            return cumulative_.back();
        }
        /** The point at arc length s, clamped to [0, length()]. */
        Vec2 point(double s) const;
        /** Heading of the tangent at s: the segment containing s (at a corner, the one starting there). */
        double heading(double s) const;
        const std::vector<Vec2> &points() const
        {
            return points_;
        }

    private:
        std::size_t segmentAt(double s) const;

        std::vector<Vec2> points_;
        std::vector<double> cumulative_; // arc length at each point
    };

    /** Rows of the lattice: on the path (q), above it on the left normal (p), below it (r). */
    enum class LatticeRow : std::uint8_t
    {
        On,
        Above,
        Below
    };

    /** The nine directed edge kinds of Eq. 5, for segment j: q^j->q^{j+1}, q^j->p^j, q^j->r^j,
        p^j->q^{j+1}, r^j->q^{j+1}, p^j->p^{j+1}, r^j->r^{j+1}, q^j->p^{j+1}, q^j->r^{j+1}. */
    enum class LatticeEdgeKind : std::uint8_t
    {
        OnOn,
        OnAbove,
        OnBelow,
        AboveOn,
        BelowOn,
        AboveAbove,
        BelowBelow,
        OnAboveNext,
        OnBelowNext
    };
    constexpr int latticeEdgeKindCount = 9;

    struct LatticeVertex
    {
        Pose pose;
        LatticeRow row = LatticeRow::On;
        int index = 0;    // j, 0-based: q^{j+1} of the paper has index j
        double arc = 0.0; // arc length of the vertex's station along the reference path
        int station = 0;  // 2j for q^j, 2j+1 for p^j and r^j: edges always increase it
    };

    struct LatticeEdge
    {
        LatticeEdgeKind kind = LatticeEdgeKind::OnOn;
        double length = 0.0; // Euclidean length of the segment
        std::size_t id = 0;  // 0..numEdges-1, in insertion order
    };

    using LatticeGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, LatticeVertex,
                                               LatticeEdge, boost::no_property, boost::vecS>;
    using LatticeVertexId = LatticeGraph::vertex_descriptor;

    class LatticeRoadmap
    {
    public:
        static constexpr double unreachable = std::numeric_limits<double>::infinity();
        /** Points on the path a lattice may have (three vertices each, about 200 bytes a point with
            edges and costs): as many as a reference may have (ReferencePlannerSettings::maxPoints). */
        static constexpr std::size_t maxLatticePoints = 1000000;

        /** Builds G_i for the robot with base b and height h (both > 0). The start and goal poses
            are the robot's exactly; vertices that are not valid on the map are dropped, and so are
            edges whose motion is not: an edge is accepted at once when the map clearances of its
            two end footprints sum to more than the largest displacement of a footprint point over
            the motion (then no instant can touch the map), otherwise it is sampled conservatively
            with motionValidOnMap, no point moving more than maxStep between samples. Throws
            PlanningError when the start or goal pose itself is invalid, or when the lattice would
            have more than maxLatticePoints points (a base far too small for the path). */
        LatticeRoadmap(const RobotSpec &robot, const ReferencePath &path, double base, double height,
                       const ObstacleMap &map, double maxStep);

        const LatticeGraph &graph() const
        {
            return graph_;
        }
        LatticeVertexId start() const
        {
            return start_;
        }
        LatticeVertexId goal() const
        {
            return goal_;
        }
        /** R = 1 + ceil(L / b), the number of points on the path. */
        int points() const
        {
            return points_;
        }
        /** L / (R - 1) <= b, the arc length between consecutive q points. */
        double spacing() const
        {
            return spacing_;
        }
        double pathLength() const
        {
            return pathLength_;
        }
        std::size_t numVertices() const
        {
            return boost::num_vertices(graph_);
        }
        std::size_t numEdges() const
        {
            return boost::num_edges(graph_);
        }
        /** Lattice points and edges of Eqs. 3-5 that were not valid on the map. */
        std::size_t droppedVertices() const
        {
            return droppedVertices_;
        }
        std::size_t droppedEdges() const
        {
            return droppedEdges_;
        }
        const LatticeVertex &vertex(LatticeVertexId v) const
        {
            return graph_[v];
        }
        /** Shortest-path distance from each vertex to the goal in G_i (Dijkstra on the reversed
            graph); `unreachable` when there is no path. */
        const std::vector<double> &costToGo() const
        {
            return costToGo_;
        }

    private:
        void computeCostToGo();

        LatticeGraph graph_;
        LatticeVertexId start_ = 0;
        LatticeVertexId goal_ = 0;
        int points_ = 0;
        double spacing_ = 0.0;
        double pathLength_ = 0.0;
        std::size_t droppedVertices_ = 0;
        std::size_t droppedEdges_ = 0;
        std::vector<double> costToGo_;
    };

    /** The lattices of a scenario's robots in robot order, the one way every planner, the lattice
        pipeline and its plans take them: immutable once built, shared by whoever still needs them
        (a planner searching them, a plan drawing them). */
    using Lattices = std::vector<std::shared_ptr<const LatticeRoadmap>>;
} // namespace junction::planners
