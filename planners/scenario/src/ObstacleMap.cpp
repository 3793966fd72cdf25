#include "junction/planners/scenario/ObstacleMap.h"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>
#include <limits>
#include <vector>

namespace junction::planners
{
    namespace bg = boost::geometry;
    namespace bgi = boost::geometry::index;

    namespace
    {
        using BgPoint = bg::model::point<double, 2, bg::cs::cartesian>;
        using BgBox = bg::model::box<BgPoint>;
        using Entry = std::pair<BgBox, std::size_t>;

        template <typename Points> BgBox boundingBox(const Points &points)
        {
            double xlo = std::numeric_limits<double>::infinity(), ylo = xlo;
            double xhi = -xlo, yhi = -xlo;
            for (const Vec2 &p : points)
            {
                xlo = std::min(xlo, p.x);
                xhi = std::max(xhi, p.x);
                ylo = std::min(ylo, p.y);
                yhi = std::max(yhi, p.y);
            }
            return {BgPoint(xlo, ylo), BgPoint(xhi, yhi)};
        }
    } // namespace

    struct ObstacleMap::Index
    {
        bgi::rtree<Entry, bgi::quadratic<16>> tree;
    };

    ObstacleMap::ObstacleMap(const MapSpec &map)
      : map_(map)
      , index_(std::make_unique<Index>())
    {
        std::vector<Entry> entries;
        entries.reserve(map_.obstacles.size());
        for (std::size_t i = 0; i < map_.obstacles.size(); ++i)
            entries.emplace_back(boundingBox(map_.obstacles[i]), i);
        index_->tree = bgi::rtree<Entry, bgi::quadratic<16>>(entries.begin(), entries.end()); // bulk load
    }

    ObstacleMap::~ObstacleMap() = default;

    namespace
    {
        bool cornersInside(const BoxCorners &c, const MapSpec &map)
        {
            for (const Vec2 &p : c)
                if (p.x < 0.0 || p.y < 0.0 || p.x > map.width || p.y > map.height)
                    return false;
            return true;
        }
    } // namespace

    bool ObstacleMap::insideMap(const OrientedBox &box) const
    {
        return cornersInside(corners(box), map_);
    }

    int ObstacleMap::overlappingObstacle(const OrientedBox &box) const
    {
        return overlappingObstacle(corners(box));
    }

    // The footprint's corners are computed once per query (their sin and cos dominated the
    // lattices' edge checks when every test made its own).
    int ObstacleMap::overlappingObstacle(const BoxCorners &c) const
    {
        const BgBox query = boundingBox(c);
        for (auto it = index_->tree.qbegin(bgi::intersects(query)); it != index_->tree.qend(); ++it)
            if (overlaps(c, map_.obstacles[it->second]))
                return static_cast<int>(it->second);
        return -1;
    }

    bool ObstacleMap::overlapsObstacle(const BoxCorners &c) const
    {
        // The tree's plain query: the incremental iterator of overlappingObstacle allocates its
        // stack on every call, and the edge checks of the lattices ask this hundreds of thousands
        // of times per evaluation.
        bool hit = false;
        index_->tree.query(bgi::intersects(boundingBox(c)), boost::make_function_output_iterator(
                                                                [&](const Entry &e)
                                                                {
                                                                    if (!hit && overlaps(c, map_.obstacles[e.second]))
                                                                        hit = true;
                                                                }));
        return hit;
    }

    bool ObstacleMap::isValid(const OrientedBox &box) const
    {
        const BoxCorners c = corners(box);
        return cornersInside(c, map_) && !overlapsObstacle(c);
    }

    double ObstacleMap::clearance(const OrientedBox &box) const
    {
        const BoxCorners c = corners(box);
        if (!cornersInside(c, map_) || overlapsObstacle(c))
            return 0.0;
        double best = std::numeric_limits<double>::infinity();
        for (const Vec2 &p : c) // the box is convex, so its corners are nearest to the border
            best = std::min({best, p.x, p.y, map_.width - p.x, map_.height - p.y});
        if (map_.obstacles.empty())
            return best; // a nearest query for k = 0 is undefined (Boost asserts k > 0)
        // Obstacles by increasing bounding-box distance; a box distance is a lower bound of the
        // true distance, so the search stops once it exceeds the best found.
        const BgBox query = boundingBox(c);
        for (auto it = index_->tree.qbegin(bgi::nearest(query, static_cast<unsigned>(map_.obstacles.size())));
             it != index_->tree.qend(); ++it)
        {
            if (bg::distance(query, it->first) >= best)
                break;
            best = std::min(best, distance(c, map_.obstacles[it->second]));
        }
        return best;
    }
} // namespace junction::planners
