#include "junction/planners/lattice/LatticePicture.h"

#include "junction/planners/scenario/Svg.h"

namespace junction::planners
{
    std::string latticePicture(const Scenario &s, const std::vector<const LatticeRoadmap *> &roadmaps,
                               const std::string &title, double pixels)
    {
        std::vector<std::vector<Vec2>> vertices(roadmaps.size());
        for (std::size_t i = 0; i < roadmaps.size(); ++i)
            for (const auto v : boost::make_iterator_range(boost::vertices(roadmaps[i]->graph())))
                vertices[i].push_back({roadmaps[i]->graph()[v].pose.x, roadmaps[i]->graph()[v].pose.y});
        const SvgWindow window = usedRegion(s, vertices);
        const double scale = pictureScale(window, pixels);
        const std::string note = "dashed: reference paths";
        SvgCanvas canvas(window, scale, 34.0, 24.0,
                         SvgCanvas::legendWidth(s.robots.size(), (window.upper.y - window.lower.y) * scale, note));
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
        canvas.axes();
        canvas.legend(robotLegend(s), note);
        return canvas.str();
    }

    nlohmann::json latticeEdges(const std::vector<const LatticeRoadmap *> &roadmaps)
    {
        nlohmann::json out = nlohmann::json::array();
        for (const LatticeRoadmap *roadmap : roadmaps)
        {
            const LatticeGraph &g = roadmap->graph();
            nlohmann::json edges = nlohmann::json::array();
            for (const auto &e : boost::make_iterator_range(boost::edges(g)))
            {
                const Pose &a = g[boost::source(e, g)].pose;
                const Pose &b = g[boost::target(e, g)].pose;
                edges.push_back({a.x, a.y, b.x, b.y});
            }
            out.push_back(std::move(edges));
        }
        return out;
    }
} // namespace junction::planners
