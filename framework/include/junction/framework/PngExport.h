#pragma once
// A PNG beside an SVG picture, for documents and slides that take no SVG: rendered by librsvg's
// rsvg-convert (Debian's librsvg2-bin, scripts/packages.txt) in a child process.

#include <string>

namespace junction
{
    /** Writes X.png beside X.svg (atomically) at `zoom` times the SVG's size. Returns false, writing
        nothing, when rsvg-convert is not installed; throws std::runtime_error naming the file when it
        fails on it. */
    bool writePngBeside(const std::string &svgPath, double zoom = 1.5);
} // namespace junction
