#pragma once
// A small SVG drawing helper for pictures of scenarios and trajectories: world coordinates (y up)
// mapped to pixels, shapes with plain styles, robots as rectangles in robot colours.

#include "junction/planners/scenario/Geometry.h"
#include "junction/planners/scenario/Scenario.h"

#include <string>
#include <vector>

namespace junction::planners
{
    struct SvgStyle
    {
        std::string fill = "none";
        std::string stroke = "#000000";
        double strokeWidth = 1.0; // pixels
        double opacity = 1.0;
        std::string dash; // SVG stroke-dasharray, e.g. "4 3"; empty for solid
    };

    /** The world rectangle [0, width] x [0, height] drawn at `scale` pixels per unit, with a pixel
        margin around it and room for a title line above. */
    class SvgCanvas
    {
    public:
        SvgCanvas(double width, double height, double scale, double margin = 12.0, double titleHeight = 0.0);

        void polygon(const std::vector<Vec2> &points, const SvgStyle &style);
        void polyline(const std::vector<Vec2> &points, const SvgStyle &style);
        void circle(Vec2 centre, double radius, const SvgStyle &style);
        /** A footprint rectangle with a line from its centre to its front edge showing the heading. */
        void box(const OrientedBox &box, const SvgStyle &style);
        /** Text at a world point; sizes in pixels; anchor is start, middle or end. */
        void text(Vec2 at, const std::string &content, double size, const std::string &colour = "#000000",
                  const std::string &anchor = "middle");
        /** Text in the title line above the drawing. */
        void title(const std::string &content, double size = 14.0);

        double scale() const
        {
            return scale_;
        }

        std::string str() const;
        /** Writes the picture atomically (AtomicFile.h). */
        void save(const std::string &path) const;

    private:
        std::string point(Vec2 p) const;
        std::string styleAttributes(const SvgStyle &style) const;

        double width_, height_, scale_, margin_, titleHeight_;
        std::vector<std::string> elements_;
    };

    /** Colour of robot i: 12 distinct colours, then cycling. */
    std::string robotColour(std::size_t i);

    /** Map background, border and obstacles. */
    void drawMap(SvgCanvas &canvas, const MapSpec &map);

    /** A robot footprint at a pose: filled (a start, a snapshot) or outlined (a goal). */
    void drawRobot(SvgCanvas &canvas, const RobotSpec &robot, const Pose &pose, const std::string &colour, bool filled);

    /** Pixels per world unit for a picture about `pixels` wide or high, whichever is larger. */
    double pictureScale(const MapSpec &map, double pixels);

    /** Every robot's goal outlined and start filled, in robot colours. */
    void drawStartsAndGoals(SvgCanvas &canvas, const Scenario &scenario);

    /** Picture of a scenario: map, dashed reference paths, starts filled, goals outlined, robot ids at
        the starts; about `pixels` wide or high, whichever is larger. */
    SvgCanvas drawScenario(const Scenario &scenario, double pixels = 600.0);

    /** Escapes &, <, >, " and ' for SVG text and attributes. */
    std::string xmlEscape(const std::string &text);

    /** One named set of points of a scatter picture. */
    struct ScatterSeries
    {
        std::string name;
        std::vector<Vec2> points;
    };

    /** A scatter picture: the series in robot colours with a legend, axes padded around the points,
        five labelled grid lines per axis (the length-against-makespan pictures of compare and report). */
    std::string scatterPicture(const std::string &title, const std::string &xLabel, const std::string &yLabel,
                               const std::vector<ScatterSeries> &series);
} // namespace junction::planners
