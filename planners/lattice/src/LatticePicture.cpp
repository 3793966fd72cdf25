#include "junction/planners/lattice/LatticePicture.h"

#include "junction/planners/scenario/Svg.h"

namespace junction::planners
{
    std::string latticePicture(const Scenario &s, const std::vector<const LatticeRoadmap *> &roadmaps,
                               const std::string &title, double pixels)
    {
        SvgCanvas canvas(s.map.width, s.map.height, pictureScale(s.map, pixels), 12.0, 24.0);
        canvas.title(title, 13.0);
        drawMap(canvas, s.map);
        for (std::size_t i = 0; i < roadmaps.size(); ++i)
        {
            const LatticeGraph &g = roadmaps[i]->graph();
            const SvgStyle edge{"none", robotColour(i), 0.6, 0.45, ""};
            for (const auto &e : boost::make_iterator_range(boost::edges(g)))
            {
                const Pose &a = g[boost::source(e, g)].pose;
                const Pose &b = g[boost::target(e, g)].pose;
                canvas.polyline({{a.x, a.y}, {b.x, b.y}}, edge);
            }
            const SvgStyle vertex{robotColour(i), "none", 0.0, 0.8, ""};
            for (const auto v : boost::make_iterator_range(boost::vertices(g)))
                canvas.circle({g[v].pose.x, g[v].pose.y}, 0.18, vertex);
        }
        for (std::size_t i = 0; i < s.robots.size(); ++i)
            canvas.polyline(s.robots[i].reference, {"none", robotColour(i), 1.2, 0.9, "4 3"});
        drawStartsAndGoals(canvas, s);
        return canvas.str();
    }
} // namespace junction::planners
