#include "junction/planners/scenario/SolutionPictures.h"

#include "junction/planners/scenario/PlanningError.h"
#include "junction/planners/scenario/Svg.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace junction::planners
{
    namespace
    {
        std::vector<Vec2> pathUntil(const RobotTrajectory &t, double time)
        {
            std::vector<Vec2> points;
            for (const Waypoint &w : t.waypoints)
            {
                if (w.t >= time)
                    break;
                points.push_back({w.pose.x, w.pose.y});
            }
            const Pose now = t.poseAt(time);
            points.push_back({now.x, now.y});
            return points;
        }

        /** The document without its XML declaration, as an element placed at (x, y). */
        std::string nested(const SvgCanvas &canvas, double x, double y)
        {
            std::string text = canvas.str();
            if (text.rfind("<?xml", 0) == 0)
                text.erase(0, text.find('\n') + 1);
            std::ostringstream at;
            at << "<svg x=\"" << x << "\" y=\"" << y << "\" ";
            return at.str() + text.substr(std::string("<svg ").size());
        }
    } // namespace

    std::string trajectoryPicture(const Scenario &s, const std::vector<RobotTrajectory> &trajectories,
                                  const std::string &title, double pixels)
    {
        SvgCanvas canvas(s.map.width, s.map.height, pictureScale(s.map, pixels), 12.0, 24.0);
        canvas.title(title, 13.0);
        drawMap(canvas, s.map);
        drawStartsAndGoals(canvas, s);
        for (std::size_t i = 0; i < trajectories.size(); ++i)
            canvas.polyline(pathUntil(trajectories[i], trajectories[i].arrival()),
                            {"none", robotColour(i), 2.0, 0.9, ""});
        return canvas.str();
    }

    std::string snapshotPicture(const Scenario &s, const std::vector<RobotTrajectory> &trajectories, std::size_t count,
                                std::size_t columns, double panelPixels)
    {
        if (count < 2 || columns == 0)
            throw PlanningError("snapshot picture: needs at least two panels and one column");
        double makespan = 0.0;
        for (const RobotTrajectory &t : trajectories)
            makespan = std::max(makespan, t.arrival());
        const double scale = pictureScale(s.map, panelPixels);
        std::vector<std::string> panels;
        double panelWidth = 0.0, panelHeight = 0.0;
        for (std::size_t k = 0; k < count; ++k)
        {
            const double time = makespan * double(k) / double(count - 1);
            SvgCanvas canvas(s.map.width, s.map.height, scale, 8.0, 20.0);
            std::ostringstream title;
            title << (k == 0           ? "start"
                      : k + 1 == count ? "end"
                                       : std::to_string(k + 1))
                  << ", t = " << std::fixed << std::setprecision(1) << time;
            canvas.title(title.str(), 11.0);
            drawMap(canvas, s.map);
            for (std::size_t i = 0; i < trajectories.size(); ++i)
                canvas.polyline(pathUntil(trajectories[i], time), {"none", robotColour(i), 1.0, 0.6, ""});
            for (std::size_t i = 0; i < trajectories.size(); ++i)
                drawRobot(canvas, s.robots[i], trajectories[i].poseAt(time), robotColour(i), true);
            panelWidth = s.map.width * scale + 16.0;
            panelHeight = s.map.height * scale + 16.0 + 20.0;
            panels.push_back(nested(canvas, double(k % columns) * panelWidth, double(k / columns) * panelHeight));
        }
        const std::size_t rows = (count + columns - 1) / columns;
        const double width = double(std::min(count, columns)) * panelWidth;
        const double height = double(rows) * panelHeight;
        std::ostringstream out;
        out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width
            << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n";
        for (const std::string &panel : panels)
            out << panel;
        out << "</svg>\n";
        return out.str();
    }
} // namespace junction::planners
