#include "junction/framework/Colour.h"

#include <catch2/catch.hpp>
#include <stdexcept>

using namespace junction;

TEST_CASE("colour: WCAG luminance and contrast of known pairs", "[colour]")
{
    CHECK(relativeLuminance("#000000") == 0.0);
    CHECK(relativeLuminance("#ffffff") == Approx(1.0));
    CHECK(relativeLuminance("#fff") == Approx(1.0));
    CHECK(contrastRatio("#000000", "#ffffff") == Approx(21.0));
    CHECK(contrastRatio("#ffffff", "#000000") == Approx(21.0));
    // WebAIM's checker: #777777 on white is 4.48, #767676 is 4.54.
    CHECK(contrastRatio("#777777", "#ffffff") == Approx(4.48).margin(0.005));
    CHECK(contrastRatio("#767676", "#ffffff") == Approx(4.54).margin(0.005));
    CHECK_THROWS_AS(relativeLuminance("red"), std::invalid_argument);
    CHECK_THROWS_AS(relativeLuminance("#12345"), std::invalid_argument);
}

TEST_CASE("colour: legibleOn darkens just enough, keeps legible colours", "[colour]")
{
    CHECK(legibleOn("#1f4e9c", "#ffffff") == "#1f4e9c"); // 8.2 already
    const std::string orange = legibleOn("#ff7f0e", "#f4f4f4");
    CHECK(contrastRatio("#ff7f0e", "#f4f4f4") < 4.5);
    CHECK(contrastRatio(orange, "#f4f4f4") >= 4.5);
    CHECK(contrastRatio(orange, "#f4f4f4") < 5.0); // no darker than needed (1 % steps)
}

TEST_CASE("colour: colourOfLuminance hits the luminance", "[colour]")
{
    for (double hue : {0.0, 60.0, 137.5, 240.0, 359.0})
        CHECK(relativeLuminance(colourOfLuminance(hue, 0.85, 0.12)) == Approx(0.12).margin(0.01));
}
