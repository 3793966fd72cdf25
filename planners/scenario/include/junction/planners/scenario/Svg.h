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

    /** A world rectangle: the part of a map a picture shows. */
    struct SvgWindow
    {
        Vec2 lower;
        Vec2 upper;
    };

    /** The world rectangle [0, width] x [0, height] drawn at `scale` pixels per unit, with a pixel
        margin around it and room for a title line above. */
    class SvgCanvas
    {
    public:
        SvgCanvas(double width, double height, double scale, double margin = 12.0, double titleHeight = 0.0);
        /** A crop: only `window` is drawn (shapes are clipped to it), with `right` extra pixels on the
            right for a legend. */
        SvgCanvas(const SvgWindow &window, double scale, double margin, double titleHeight, double right = 0.0);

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
        /** Axes along the bottom and left edges of the window, ticks labelled in metres (1, 2, 5, 10,
            ... apart, at least about 45 pixels), in the margin (which should be about 30 pixels). */
        void axes(double size = 9.0);
        /** A key in the right-hand room (see the crop constructor): a swatch and a label per entry,
            in as many columns as the height needs, then an optional note line. */
        void legend(const std::vector<std::pair<std::string, std::string>> &colourAndLabel,
                    const std::string &note = {}, double size = 10.0);
        /** Pixels the legend of n entries and its note (legend()'s) needs on the right for a
            drawing h pixels high. */
        static double legendWidth(std::size_t n, double h, const std::string &note = {}, double size = 10.0);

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

        double x0_ = 0.0, y0_ = 0.0; // the window's lower corner
        double width_, height_, scale_, margin_, titleHeight_;
        double right_ = 0.0;
        bool clipped_ = false;
        std::vector<std::string> elements_; // in the window (clipped when cropped)
        std::vector<std::string> overlay_;  // title, axes, legend
    };

    /** Pixels of margin around a cropped picture with axes: room for their labels. */
    constexpr double kAxisMargin = 34.0;

    /** Colour of robot i: a 12-colour palette, then generated ones (each robot its own, legible on white). */
    std::string robotColour(std::size_t i);

    /** The map's ground, under the robots and their ids. */
    inline const std::string kMapBackground = "#f4f4f4";

    /** The robot's id beside a pose, on the left of its heading, in the colour darkened for text
        on the map (legibleOn). */
    void drawRobotId(SvgCanvas &canvas, const RobotSpec &robot, const Pose &at, const std::string &colour);

    /** Map background, border and obstacles. */
    void drawMap(SvgCanvas &canvas, const MapSpec &map);

    /** A robot footprint at a pose: filled (a start, a snapshot) or outlined (a goal). */
    void drawRobot(SvgCanvas &canvas, const RobotSpec &robot, const Pose &pose, const std::string &colour, bool filled);

    /** Pixels per world unit for a picture about `pixels` wide or high, whichever is larger. */
    double pictureScale(const MapSpec &map, double pixels);
    double pictureScale(const SvgWindow &window, double pixels);

    /** The region a scenario's robots use (starts, goals, references, the trajectories' waypoints,
        each grown by the footprint's half diagonal), with `margin` world units around it, within the
        map. */
    SvgWindow usedRegion(const Scenario &scenario, const std::vector<std::vector<Vec2>> &paths = {},
                         double margin = 3.0);

    /** One legend entry per robot: its colour and id. */
    std::vector<std::pair<std::string, std::string>> robotLegend(const Scenario &scenario);

    /** Every robot's goal outlined and start filled, in robot colours. */
    void drawStartsAndGoals(SvgCanvas &canvas, const Scenario &scenario);

    /** Picture of a scenario: map, dashed reference paths, starts filled, goals outlined, robot ids at
        the starts; cropped to usedRegion with axes in metres and a legend of the ids; the region
        about `pixels` wide or high, whichever is larger. */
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
