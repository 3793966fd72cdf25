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

        std::vector<std::vector<Vec2>> paths(const std::vector<RobotTrajectory> &trajectories)
        {
            std::vector<std::vector<Vec2>> out;
            for (const RobotTrajectory &t : trajectories)
                out.push_back(pathUntil(t, t.arrival()));
            return out;
        }

        double makespanOf(const std::vector<RobotTrajectory> &trajectories)
        {
            double makespan = 0.0;
            for (const RobotTrajectory &t : trajectories)
                makespan = std::max(makespan, t.arrival());
            return makespan;
        }

        /** A round time step giving about ten ticks over the makespan. */
        double tickStep(double makespan)
        {
            const double raw = std::max(makespan, 1e-9) / 10.0;
            const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
            for (double m : {1.0, 2.0, 5.0})
                if (m * magnitude >= raw)
                    return m * magnitude;
            return 10.0 * magnitude;
        }

        std::string number(double v)
        {
            std::ostringstream out;
            out << std::setprecision(3) << v;
            return out.str();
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
        const SvgWindow window = usedRegion(s, paths(trajectories));
        const double scale = pictureScale(window, pixels);
        const double h = (window.upper.y - window.lower.y) * scale;
        const double makespan = makespanOf(trajectories), step = tickStep(makespan);
        const std::string note = "dots every " + number(step) + " s; makespan " + number(makespan) + " s";
        SvgCanvas canvas(window, scale, kAxisMargin, 24.0, SvgCanvas::legendWidth(s.robots.size(), h, note));
        canvas.title(title, 13.0);
        drawMap(canvas, s.map);
        drawStartsAndGoals(canvas, s);
        for (std::size_t i = 0; i < trajectories.size(); ++i)
            canvas.polyline(pathUntil(trajectories[i], trajectories[i].arrival()),
                            {"none", robotColour(i), 2.0, 0.9, ""});
        // Time as ticks: a dot every `step` time units along each trail, while the robot moves.
        for (std::size_t i = 0; i < trajectories.size(); ++i)
            for (double t = step; t < trajectories[i].arrival(); t += step)
            {
                const Pose p = trajectories[i].poseAt(t);
                canvas.circle({p.x, p.y}, 2.6 / scale, {robotColour(i), "#ffffff", 0.8, 1.0, ""});
            }
        for (std::size_t i = 0; i < s.robots.size(); ++i)
            drawRobotId(canvas, s.robots[i], s.robots[i].start, robotColour(i));
        canvas.axes();
        canvas.legend(robotLegend(s), note);
        return canvas.str();
    }

    std::string snapshotPicture(const Scenario &s, const std::vector<RobotTrajectory> &trajectories, std::size_t count,
                                std::size_t columns, double panelPixels)
    {
        if (count < 2 || columns == 0)
            throw PlanningError("snapshot picture: needs at least two panels and one column");
        const double makespan = makespanOf(trajectories);
        const SvgWindow window = usedRegion(s, paths(trajectories));
        const double scale = pictureScale(window, panelPixels);
        const double w = (window.upper.x - window.lower.x) * scale, h = (window.upper.y - window.lower.y) * scale;
        const double margin = kAxisMargin, titleHeight = 22.0;
        const double panelWidth = w + 2.0 * margin, panelHeight = h + 2.0 * margin + titleHeight;
        std::vector<std::string> panels;
        for (std::size_t k = 0; k < count; ++k)
        {
            const double time = makespan * double(k) / double(count - 1);
            SvgCanvas canvas(window, scale, margin, titleHeight);
            std::ostringstream title;
            title << (k == 0           ? "start"
                      : k + 1 == count ? "end"
                                       : "snapshot " + std::to_string(k + 1))
                  << ", t = " << std::fixed << std::setprecision(1) << time << " s of " << makespan;
            canvas.title(title.str(), 12.0);
            drawMap(canvas, s.map);
            for (std::size_t i = 0; i < trajectories.size(); ++i)
            {
                const Pose goal = trajectories[i].waypoints.back().pose;
                drawRobot(canvas, s.robots[i], goal, robotColour(i), false);
                canvas.polyline(pathUntil(trajectories[i], time), {"none", robotColour(i), 1.5, 0.7, ""});
            }
            for (std::size_t i = 0; i < trajectories.size(); ++i)
                drawRobot(canvas, s.robots[i], trajectories[i].poseAt(time), robotColour(i), true);
            for (std::size_t i = 0; i < trajectories.size(); ++i)
                drawRobotId(canvas, s.robots[i], trajectories[i].poseAt(time), robotColour(i));
            canvas.axes();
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
