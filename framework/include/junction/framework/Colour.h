#pragma once
// Colours of the pictures and charts as "#rrggbb": WCAG 2 relative luminance and contrast ratio
// (https://www.w3.org/TR/WCAG21/#dfn-contrast-ratio), so that legibility is computed, not guessed.

#include <string>

namespace junction
{
    /** WCAG relative luminance of "#rrggbb" (or "#rgb"), in [0, 1]. Throws std::invalid_argument
        for another text. */
    double relativeLuminance(const std::string &hex);

    /** WCAG contrast ratio (L_lighter + 0.05) / (L_darker + 0.05), in [1, 21]; 4.5 is the level for
        normal text, 3 for large text and graphics. */
    double contrastRatio(const std::string &a, const std::string &b);

    /** The colour, darkened (towards black, keeping its hue) just enough for a contrast ratio of at
        least `ratio` against `background`; unchanged when it has it already. */
    std::string legibleOn(const std::string &colour, const std::string &background, double ratio = 4.5);

    /** "#rrggbb" of a hue (degrees) and saturation (0..1) whose relative luminance is `luminance`
        (HSL lightness found by bisection). */
    std::string colourOfLuminance(double hue, double saturation, double luminance);
} // namespace junction
