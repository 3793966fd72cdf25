#include "junction/framework/Colour.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace junction
{
    namespace
    {
        std::array<double, 3> channels(const std::string &hex)
        {
            const auto digit = [&](char c)
            {
                if (c >= '0' && c <= '9')
                    return c - '0';
                if (c >= 'a' && c <= 'f')
                    return c - 'a' + 10;
                if (c >= 'A' && c <= 'F')
                    return c - 'A' + 10;
                throw std::invalid_argument("not a colour '#rrggbb': '" + hex + "'");
            };
            if (hex.size() == 4 && hex[0] == '#')
                return {digit(hex[1]) * 17 / 255.0, digit(hex[2]) * 17 / 255.0, digit(hex[3]) * 17 / 255.0};
            if (hex.size() != 7 || hex[0] != '#')
                throw std::invalid_argument("not a colour '#rrggbb': '" + hex + "'");
            std::array<double, 3> c{};
            for (int k = 0; k < 3; ++k)
                c[k] = (digit(hex[1 + 2 * k]) * 16 + digit(hex[2 + 2 * k])) / 255.0;
            return c;
        }

        double luminanceOf(const std::array<double, 3> &rgb)
        {
            const auto linear = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
            return 0.2126 * linear(rgb[0]) + 0.7152 * linear(rgb[1]) + 0.0722 * linear(rgb[2]);
        }

        std::array<double, 3> fromHsl(double hue, double s, double l)
        {
            const double c = (1.0 - std::abs(2.0 * l - 1.0)) * s;
            const double h = std::fmod(hue, 360.0) / 60.0;
            const double x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0));
            std::array<double, 3> rgb{};
            if (h < 1)
                rgb = {c, x, 0};
            else if (h < 2)
                rgb = {x, c, 0};
            else if (h < 3)
                rgb = {0, c, x};
            else if (h < 4)
                rgb = {0, x, c};
            else if (h < 5)
                rgb = {x, 0, c};
            else
                rgb = {c, 0, x};
            for (double &v : rgb)
                v = std::clamp(v + l - 0.5 * c, 0.0, 1.0);
            return rgb;
        }

        std::string hexOf(const std::array<double, 3> &rgb)
        {
            char text[8];
            std::snprintf(text, sizeof text, "#%02x%02x%02x", int(std::lround(rgb[0] * 255)),
                          int(std::lround(rgb[1] * 255)), int(std::lround(rgb[2] * 255)));
            return text;
        }
    } // namespace

    double relativeLuminance(const std::string &hex)
    {
        return luminanceOf(channels(hex));
    }

    double contrastRatio(const std::string &a, const std::string &b)
    {
        const double la = relativeLuminance(a), lb = relativeLuminance(b);
        return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
    }

    std::string legibleOn(const std::string &colour, const std::string &background, double ratio)
    {
        const std::array<double, 3> rgb = channels(colour);
        for (int step = 0; step <= 100; ++step)
        {
            std::array<double, 3> darker = rgb;
            for (double &v : darker)
                v *= 1.0 - 0.01 * step;
            const std::string hex = hexOf(darker);
            if (contrastRatio(hex, background) >= ratio)
                return hex;
        }
        return "#000000";
    }

    std::string colourOfLuminance(double hue, double saturation, double luminance)
    {
        double lo = 0.0, hi = 1.0; // luminance grows with HSL lightness at a fixed hue and saturation
        for (int k = 0; k < 40; ++k)
        {
            const double mid = 0.5 * (lo + hi);
            (luminanceOf(fromHsl(hue, saturation, mid)) < luminance ? lo : hi) = mid;
        }
        return hexOf(fromHsl(hue, saturation, 0.5 * (lo + hi)));
    }
} // namespace junction
