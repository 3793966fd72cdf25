#include "junction/planners/scenario/Svg.h"

#include "junction/framework/AtomicFile.h"
#include "junction/framework/Colour.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace junction::planners
{
    namespace
    {
        std::string fmt(double v)
        {
            std::ostringstream out;
            out << std::fixed << std::setprecision(2) << v;
            std::string s = out.str();
            s.erase(s.find_last_not_of('0') + 1);
            if (s.back() == '.')
                s.pop_back();
            return s == "-0" ? "0" : s;
        }
    } // namespace

    std::string xmlEscape(const std::string &text)
    {
        std::string out;
        for (char c : text)
            switch (c)
            {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&apos;";
                break;
            default:
                out += c;
            }
        return out;
    }

    SvgCanvas::SvgCanvas(double width, double height, double scale, double margin, double titleHeight)
      : width_(width)
      , height_(height)
      , scale_(scale)
      , margin_(margin)
      , titleHeight_(titleHeight)
    {
    }

    SvgCanvas::SvgCanvas(const SvgWindow &window, double scale, double margin, double titleHeight, double right)
      : x0_(window.lower.x)
      , y0_(window.lower.y)
      , width_(window.upper.x - window.lower.x)
      , height_(window.upper.y - window.lower.y)
      , scale_(scale)
      , margin_(margin)
      , titleHeight_(titleHeight)
      , right_(right)
      , clipped_(true)
    {
    }

    std::string SvgCanvas::point(Vec2 p) const
    {
        std::ostringstream out;
        out << fmt(margin_ + (p.x - x0_) * scale_) << ','
            << fmt(titleHeight_ + margin_ + (y0_ + height_ - p.y) * scale_);
        return out.str();
    }

    std::string SvgCanvas::styleAttributes(const SvgStyle &style) const
    {
        std::ostringstream a;
        a << "fill=\"" << xmlEscape(style.fill) << "\" stroke=\"" << xmlEscape(style.stroke) << "\" stroke-width=\""
          << fmt(style.strokeWidth) << '"';
        if (style.opacity < 1.0)
        {
            // A shape that paints only its stroke or only its fill looks the same with that paint's
            // opacity, and renderers draw it directly instead of compositing a group per element
            // (rsvg-convert: a lattice picture of 16 robots in 0.55 s instead of 12.4 s).
            const bool stroked = style.stroke != "none" && style.strokeWidth > 0.0, filled = style.fill != "none";
            const char *attribute = stroked && filled ? "opacity" : stroked ? "stroke-opacity" : "fill-opacity";
            a << ' ' << attribute << "=\"" << fmt(style.opacity) << '"';
        }
        if (!style.dash.empty())
            a << " stroke-dasharray=\"" << xmlEscape(style.dash) << '"';
        a << " stroke-linejoin=\"round\"";
        return a.str();
    }

    void SvgCanvas::polygon(const std::vector<Vec2> &points, const SvgStyle &style)
    {
        std::ostringstream e;
        e << "<polygon points=\"";
        for (std::size_t i = 0; i < points.size(); ++i)
            e << (i ? " " : "") << point(points[i]);
        e << "\" " << styleAttributes(style) << "/>";
        elements_.push_back(e.str());
    }

    void SvgCanvas::polyline(const std::vector<Vec2> &points, const SvgStyle &style)
    {
        std::ostringstream e;
        e << "<polyline points=\"";
        for (std::size_t i = 0; i < points.size(); ++i)
            e << (i ? " " : "") << point(points[i]);
        e << "\" " << styleAttributes(style) << "/>";
        elements_.push_back(e.str());
    }

    void SvgCanvas::circle(Vec2 centre, double radius, const SvgStyle &style)
    {
        std::ostringstream e;
        e << "<circle cx=\"" << fmt(margin_ + (centre.x - x0_) * scale_) << "\" cy=\""
          << fmt(titleHeight_ + margin_ + (y0_ + height_ - centre.y) * scale_) << "\" r=\"" << fmt(radius * scale_)
          << "\" " << styleAttributes(style) << "/>";
        elements_.push_back(e.str());
    }

    void SvgCanvas::box(const OrientedBox &b, const SvgStyle &style)
    {
        const auto c = corners(b);
        polygon({c.begin(), c.end()}, style);
        const Vec2 front{b.pose.x + 0.5 * b.length * std::cos(b.pose.theta),
                         b.pose.y + 0.5 * b.length * std::sin(b.pose.theta)};
        SvgStyle marker = style;
        marker.fill = "none";
        marker.dash.clear();
        marker.stroke = style.fill != "none" ? "#ffffff" : style.stroke;
        polyline({{b.pose.x, b.pose.y}, front}, marker);
    }

    void SvgCanvas::text(Vec2 at, const std::string &content, double size, const std::string &colour,
                         const std::string &anchor)
    {
        std::ostringstream e;
        e << "<text x=\"" << fmt(margin_ + (at.x - x0_) * scale_) << "\" y=\""
          << fmt(titleHeight_ + margin_ + (y0_ + height_ - at.y) * scale_)
          << "\" font-family=\"sans-serif\" font-size=\"" << fmt(size) << "\" fill=\"" << xmlEscape(colour)
          << "\" text-anchor=\"" << xmlEscape(anchor) << "\" dominant-baseline=\"middle\">" << xmlEscape(content)
          << "</text>";
        elements_.push_back(e.str());
    }

    void SvgCanvas::title(const std::string &content, double size)
    {
        std::ostringstream e;
        e << "<text x=\"" << fmt(margin_) << "\" y=\"" << fmt(margin_ + 0.5 * titleHeight_)
          << "\" font-family=\"sans-serif\" font-size=\"" << fmt(size) << "\" dominant-baseline=\"middle\">"
          << xmlEscape(content) << "</text>";
        overlay_.push_back(e.str());
    }

    void SvgCanvas::axes(double size)
    {
        const double step = [&]
        {
            for (double s : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0})
                if (s * scale_ >= 45.0)
                    return s;
            return 1000.0;
        }();
        const double left = margin_, top = titleHeight_ + margin_;
        const double right = left + width_ * scale_, bottom = top + height_ * scale_;
        std::ostringstream e;
        e << "<g font-family=\"sans-serif\" font-size=\"" << fmt(size) << "\" fill=\"#333333\" stroke=\"#333333\" "
          << "stroke-width=\"1\"><polyline fill=\"none\" points=\"" << fmt(left) << ',' << fmt(top) << ' ' << fmt(left)
          << ',' << fmt(bottom) << ' ' << fmt(right) << ',' << fmt(bottom) << "\"/>";
        for (double v = std::ceil(x0_ / step - 1e-9) * step; v <= x0_ + width_ + 1e-9; v += step)
        {
            const double x = left + (v - x0_) * scale_;
            e << "<line x1=\"" << fmt(x) << "\" y1=\"" << fmt(bottom) << "\" x2=\"" << fmt(x) << "\" y2=\""
              << fmt(bottom + 4) << "\"/><text stroke=\"none\" x=\"" << fmt(x) << "\" y=\"" << fmt(bottom + 5 + size)
              << "\" text-anchor=\"middle\">" << fmt(v) << "</text>";
        }
        for (double v = std::ceil(y0_ / step - 1e-9) * step; v <= y0_ + height_ + 1e-9; v += step)
        {
            const double y = top + (y0_ + height_ - v) * scale_;
            e << "<line x1=\"" << fmt(left - 4) << "\" y1=\"" << fmt(y) << "\" x2=\"" << fmt(left) << "\" y2=\""
              << fmt(y) << "\"/><text stroke=\"none\" x=\"" << fmt(left - 6) << "\" y=\"" << fmt(y + 0.35 * size)
              << "\" text-anchor=\"end\">" << fmt(v) << "</text>";
        }
        e << "<text stroke=\"none\" x=\"" << fmt(right) << "\" y=\"" << fmt(bottom + 7 + 2 * size)
          << "\" text-anchor=\"end\">metres</text></g>";
        overlay_.push_back(e.str());
    }

    double SvgCanvas::legendWidth(std::size_t n, double h, const std::string &note, double size)
    {
        const std::size_t perColumn = std::max<std::size_t>(1, std::size_t((h - 20.0) / 14.0));
        const std::size_t columns = (n + perColumn - 1) / perColumn;
        // The note's longest line, at legend()'s 0.9 size and about 0.6 em a character of sans-serif.
        std::size_t longest = 0;
        for (std::size_t from = 0; from < note.size();)
        {
            const std::size_t end = std::min(note.find("; ", from), note.size());
            longest = std::max(longest, end - from);
            from = end + 2;
        }
        return std::max(16.0 + 64.0 * double(columns), 12.0 + 0.54 * size * double(longest));
    }

    void SvgCanvas::legend(const std::vector<std::pair<std::string, std::string>> &entries, const std::string &note,
                           double size)
    {
        const double h = height_ * scale_;
        const std::size_t perColumn = std::max<std::size_t>(1, std::size_t((h - 20.0) / 14.0));
        const double x0 = 2.0 * margin_ + width_ * scale_ + 4.0, y0 = titleHeight_ + margin_;
        std::ostringstream e;
        e << "<g font-family=\"sans-serif\" font-size=\"" << fmt(size) << "\">";
        for (std::size_t k = 0; k < entries.size(); ++k)
        {
            const double x = x0 + 64.0 * double(k / perColumn), y = y0 + 14.0 * double(k % perColumn);
            e << "<rect x=\"" << fmt(x) << "\" y=\"" << fmt(y) << "\" width=\"10\" height=\"10\" fill=\""
              << xmlEscape(entries[k].first) << "\" stroke=\"#222222\" stroke-width=\"0.5\"/><text x=\"" << fmt(x + 14)
              << "\" y=\"" << fmt(y + 9) << "\">" << xmlEscape(entries[k].second) << "</text>";
        }
        // The note one line per "; "-separated part.
        double y = y0 + 14.0 * double(std::min(entries.size(), perColumn)) + 12.0;
        for (std::size_t from = 0; from < note.size(); y += 1.3 * size)
        {
            const std::size_t end = std::min(note.find("; ", from), note.size());
            e << "<text x=\"" << fmt(x0) << "\" y=\"" << fmt(y) << "\" font-size=\"" << fmt(0.9 * size)
              << "\" fill=\"#444444\">" << xmlEscape(note.substr(from, end - from)) << "</text>";
            from = end + 2;
        }
        e << "</g>";
        overlay_.push_back(e.str());
    }

    std::string SvgCanvas::str() const
    {
        const double w = width_ * scale_ + 2.0 * margin_ + right_;
        const double h = height_ * scale_ + 2.0 * margin_ + titleHeight_;
        std::ostringstream out;
        out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
            << fmt(w) << "\" height=\"" << fmt(h) << "\" viewBox=\"0 0 " << fmt(w) << ' ' << fmt(h) << "\">\n"
            << "<rect x=\"0\" y=\"0\" width=\"" << fmt(w) << "\" height=\"" << fmt(h) << "\" fill=\"#ffffff\"/>\n";
        if (clipped_) // a nested viewport clips the drawing to the window
            out << "<svg x=\"" << fmt(margin_) << "\" y=\"" << fmt(titleHeight_ + margin_) << "\" width=\""
                << fmt(width_ * scale_) << "\" height=\"" << fmt(height_ * scale_) << "\" viewBox=\"" << fmt(margin_)
                << ' ' << fmt(titleHeight_ + margin_) << ' ' << fmt(width_ * scale_) << ' ' << fmt(height_ * scale_)
                << "\" overflow=\"hidden\">\n";
        for (const std::string &e : elements_)
            out << e << '\n';
        if (clipped_)
            out << "</svg>\n";
        for (const std::string &e : overlay_)
            out << e << '\n';
        out << "</svg>\n";
        return out.str();
    }

    void SvgCanvas::save(const std::string &path) const
    {
        writeFileAtomically(path, str());
    }

    std::string robotColour(std::size_t i)
    {
        static const char *palette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                                        "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#393b79", "#ad494a"};
        if (i < std::size(palette))
            return palette[i];
        // Beyond the palette (grids of 100 robots): hues a golden angle apart, so that neighbours in
        // id order differ most, at three luminance levels each dark enough for text on white (WCAG
        // contrast >= 4.5); every robot gets its own colour.
        static constexpr double levels[] = {0.07, 0.12, 0.17};
        return colourOfLuminance(std::fmod(static_cast<double>(i) * 137.50776405003785, 360.0), 0.85,
                                 levels[i % std::size(levels)]);
    }

    void drawMap(SvgCanvas &canvas, const MapSpec &map)
    {
        canvas.polygon({{0, 0}, {map.width, 0}, {map.width, map.height}, {0, map.height}},
                       {kMapBackground, "#333333", 1.5, 1.0, ""});
        for (const Polygon &p : map.obstacles)
            canvas.polygon(p, {"#9a9a9a", "#6a6a6a", 1.0, 1.0, ""});
    }

    void drawRobot(SvgCanvas &canvas, const RobotSpec &robot, const Pose &pose, const std::string &colour, bool filled)
    {
        canvas.box(robot.footprint(pose), {filled ? colour : "none", colour, filled ? 0.8 : 1.4, 1.0, ""});
    }

    void drawRobotId(SvgCanvas &canvas, const RobotSpec &robot, const Pose &at, const std::string &colour)
    {
        const double off = 0.5 * robot.width + 1.2;
        canvas.text({at.x - off * std::sin(at.theta), at.y + off * std::cos(at.theta)}, robot.id,
                    std::clamp(1.6 * canvas.scale(), 8.0, 12.0), legibleOn(colour, kMapBackground));
    }

    SvgCanvas drawScenario(const Scenario &s, double pixels)
    {
        // As the plan pictures (SolutionPictures.cpp): cropped to the region the robots use, axes in
        // metres, a legend of the ids.
        const SvgWindow window = usedRegion(s);
        const double scale = pictureScale(window, pixels);
        const double w = (window.upper.x - window.lower.x) * scale, h = (window.upper.y - window.lower.y) * scale;
        const double legend = SvgCanvas::legendWidth(s.robots.size(), h);
        SvgCanvas canvas(window, scale, kAxisMargin, 24.0, legend);
        const std::string title = s.description.empty() ? s.name : s.name + ": " + s.description;
        // Sans-serif glyphs average about 0.55 em: shrink the title to fit the picture's width.
        const double fit = (w + legend + 2.0 * kAxisMargin) / (0.55 * static_cast<double>(title.size()));
        canvas.title(title, std::clamp(fit, 7.0, 13.0));
        drawMap(canvas, s.map);
        for (std::size_t i = 0; i < s.robots.size(); ++i)
            canvas.polyline(s.robots[i].reference, {"none", robotColour(i), 1.2, 0.8, "4 3"});
        drawStartsAndGoals(canvas, s);
        for (std::size_t i = 0; i < s.robots.size(); ++i)
            drawRobotId(canvas, s.robots[i], s.robots[i].start, robotColour(i));
        canvas.axes();
        canvas.legend(robotLegend(s));
        return canvas;
    }

    double pictureScale(const MapSpec &map, double pixels)
    {
        return pixels / std::max(map.width, map.height);
    }

    double pictureScale(const SvgWindow &window, double pixels)
    {
        return pixels / std::max(window.upper.x - window.lower.x, window.upper.y - window.lower.y);
    }

    SvgWindow usedRegion(const Scenario &s, const std::vector<std::vector<Vec2>> &paths, double margin)
    {
        double x0 = s.map.width, y0 = s.map.height, x1 = 0.0, y1 = 0.0;
        double reach = 0.0;
        const auto grow = [&](Vec2 p)
        {
            x0 = std::min(x0, p.x - reach), x1 = std::max(x1, p.x + reach);
            y0 = std::min(y0, p.y - reach), y1 = std::max(y1, p.y + reach);
        };
        double largest = 0.0;
        for (const RobotSpec &r : s.robots)
        {
            reach = 0.5 * std::hypot(r.length, r.width);
            largest = std::max(largest, reach);
            grow({r.start.x, r.start.y});
            grow({r.goal.x, r.goal.y});
            for (const Vec2 &p : r.reference)
                grow(p);
        }
        reach = largest;
        for (const auto &path : paths)
            for (const Vec2 &p : path)
                grow(p);
        if (x1 <= x0 || y1 <= y0)
            return {{0.0, 0.0}, {s.map.width, s.map.height}};
        return {{std::max(0.0, x0 - margin), std::max(0.0, y0 - margin)},
                {std::min(s.map.width, x1 + margin), std::min(s.map.height, y1 + margin)}};
    }

    std::vector<std::pair<std::string, std::string>> robotLegend(const Scenario &s)
    {
        std::vector<std::pair<std::string, std::string>> out;
        for (std::size_t i = 0; i < s.robots.size(); ++i)
            out.emplace_back(robotColour(i), s.robots[i].id);
        return out;
    }

    void drawStartsAndGoals(SvgCanvas &canvas, const Scenario &s)
    {
        for (std::size_t i = 0; i < s.robots.size(); ++i)
        {
            drawRobot(canvas, s.robots[i], s.robots[i].goal, robotColour(i), false);
            drawRobot(canvas, s.robots[i], s.robots[i].start, robotColour(i), true);
        }
    }

    std::string scatterPicture(const std::string &title, const std::string &xLabel, const std::string &yLabel,
                               const std::vector<ScatterSeries> &series)
    {
        double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
        for (const ScatterSeries &s : series)
            for (const Vec2 &p : s.points)
            {
                xlo = std::min(xlo, p.x), xhi = std::max(xhi, p.x);
                ylo = std::min(ylo, p.y), yhi = std::max(yhi, p.y);
            }
        if (!(xlo <= xhi))
            xlo = ylo = 0.0, xhi = yhi = 1.0;
        // Axes padded by 5% (at least 1 unit) so that no point sits on the frame.
        const double padX = std::max(1.0, 0.05 * (xhi - xlo)), padY = std::max(1.0, 0.05 * (yhi - ylo));
        xlo -= padX, xhi += padX, ylo -= padY, yhi += padY;
        // World units: the plot in [left, left + w] x [bottom, bottom + h], the legend to its right.
        const double left = 14.0, bottom = 10.0, w = 100.0, h = 70.0, legend = 75.0;
        SvgCanvas canvas(left + w + legend, bottom + h + 4.0, 6.0, 12.0, 24.0);
        canvas.title(title);
        auto at = [&](double x, double y) -> Vec2 {
            return {left + (x - xlo) / (xhi - xlo) * w, bottom + (y - ylo) / (yhi - ylo) * h};
        };
        auto label = [](double v)
        {
            std::ostringstream out;
            out << std::fixed << std::setprecision(1) << v;
            return out.str();
        };
        SvgStyle frame;
        canvas.polyline({{left, bottom + h}, {left, bottom}, {left + w, bottom}}, frame);
        SvgStyle grid;
        grid.stroke = "#cccccc";
        grid.strokeWidth = 0.5;
        for (int k = 0; k <= 4; ++k)
        {
            const double fx = xlo + (xhi - xlo) * k / 4.0, fy = ylo + (yhi - ylo) * k / 4.0;
            const Vec2 px = at(fx, ylo), py = at(xlo, fy);
            canvas.polyline({px, {px.x, bottom + h}}, grid);
            canvas.polyline({py, {left + w, py.y}}, grid);
            canvas.text({px.x, bottom - 3.5}, label(fx), 11.0);
            canvas.text({left - 1.5, py.y - 0.7}, label(fy), 11.0, "#000000", "end");
        }
        canvas.text({left + w / 2.0, bottom - 8.0}, xLabel, 12.0);
        canvas.text({left + 1.0, bottom + h + 1.5}, yLabel, 12.0, "#000000", "start");
        std::size_t row = 0;
        for (std::size_t k = 0; k < series.size(); ++k)
        {
            if (series[k].points.empty())
                continue;
            SvgStyle dot;
            dot.fill = robotColour(k);
            dot.strokeWidth = 0.5;
            dot.opacity = 0.85;
            for (const Vec2 &p : series[k].points)
                canvas.circle(at(p.x, p.y), 1.0, dot);
            const Vec2 key{left + w + 5.0, bottom + h - 4.0 - 5.0 * static_cast<double>(row++)};
            canvas.circle(key, 1.0, dot);
            canvas.text({key.x + 2.5, key.y - 0.6}, series[k].name, 11.0, "#000000", "start");
        }
        return canvas.str();
    }
} // namespace junction::planners
