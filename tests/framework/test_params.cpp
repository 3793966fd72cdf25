#include "junction/framework/Params.h"
#include "junction/framework/Spec.h"

#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

using namespace junction;

namespace
{
    ParamSet sample()
    {
        ParamSet p("demo");
        p.declareReal("F", 0.7, 0.0, 2.0, "scale factor");
        p.declareInteger("NP", 10, 4, 1000, "population size");
        p.declareBoolean("archive", true, "keep an archive");
        p.declareChoice("ties", "strict", {"strict", "nonstrict"}, "selection tie rule");
        return p;
    }

    std::string errorOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const std::exception &e)
        {
            return e.what();
        }
        return "";
    }
} // namespace

TEST_CASE("declared defaults are readable and typed", "[params]")
{
    const ParamSet p = sample();
    CHECK(p.real("F") == 0.7);
    CHECK(p.integer("NP") == 10);
    CHECK(p.boolean("archive"));
    CHECK(p.choice("ties") == "strict");
    CHECK(p.toString() == "F=0.7,NP=10,archive=true,ties=strict");
}

TEST_CASE("values are validated with messages that say what is allowed", "[params]")
{
    ParamSet p = sample();
    p.set("F", "1.5");
    CHECK(p.real("F") == 1.5);
    CHECK(errorOf([&] { p.set("F", "2.5"); }) ==
          "demo: parameter F='2.5' is invalid; expected a real number in [0, 2]");
    CHECK(errorOf([&] { p.set("F", "abc"); }).find("expected a real number") != std::string::npos);
    CHECK(errorOf([&] { p.set("NP", "10.5"); }).find("expected an integer in [4, 1000]") != std::string::npos);
    CHECK(errorOf([&] { p.set("NP", "3"); }).find("NP='3'") != std::string::npos);
    CHECK(errorOf([&] { p.set("ties", "loose"); }).find("one of strict|nonstrict") != std::string::npos);
    CHECK(errorOf([&] { p.set("archive", "maybe"); }).find("true or false") != std::string::npos);
    CHECK(errorOf([&] { p.set("G", "1"); }) == "demo: unknown parameter 'G'; allowed: F, NP, archive, ties");
    CHECK(errorOf([&] { p.set("F", "nan"); }).find("invalid") != std::string::npos);
    CHECK(p.real("F") == 1.5); // rejected values change nothing
}

TEST_CASE("setAll is all or nothing", "[params]")
{
    ParamSet p = sample();
    CHECK_THROWS_AS(p.setAll({{"F", "0.9"}, {"NP", "2"}}), ParamError);
    CHECK(p.real("F") == 0.7);
    p.setAll({{"F", "0.9"}, {"NP", "20"}});
    CHECK(p.real("F") == 0.9);
    CHECK(p.integer("NP") == 20);
}

TEST_CASE("a default outside its own range is a declaration error", "[params]")
{
    ParamSet p("bad");
    CHECK_THROWS_AS(p.declareReal("x", 3.0, 0.0, 1.0, ""), ParamError);
    p.declareReal("y", 0.5, 0.0, 1.0, "");
    CHECK_THROWS_AS(p.declareReal("y", 0.5, 0.0, 1.0, ""), ParamError);
}

TEST_CASE("specs parse from strings", "[spec]")
{
    const Spec s = parseSpec("rades:F=0.7, CR=0.5");
    CHECK(s.name == "rades");
    REQUIRE(s.params.size() == 2);
    CHECK(s.params[1] == std::pair<std::string, std::string>{"CR", "0.5"});
    CHECK(parseSpec("random-search").params.empty());
    CHECK(toString(s) == "rades:F=0.7,CR=0.5");
    CHECK_THROWS_AS(parseSpec(":F=1"), ParamError);
    CHECK_THROWS_AS(parseSpec("rades:F"), ParamError);
    CHECK_THROWS_AS(parseSpec("rades:F=1,"), ParamError);
}

TEST_CASE("specs parse from YAML in three shapes", "[spec]")
{
    CHECK(toString(specFromYaml(YAML::Load("rades:F=0.6"), "s.yaml")) == "rades:F=0.6");
    CHECK(toString(specFromYaml(YAML::Load("{name: rades, F: 0.6, NP: 12}"), "s.yaml")) == "rades:F=0.6,NP=12");
    CHECK(toString(specFromYaml(YAML::Load("{rades: {F: 0.6}}"), "s.yaml")) == "rades:F=0.6");
    CHECK(toString(specFromYaml(YAML::Load("{rades: }"), "s.yaml")) == "rades");
    const std::string error = errorOf(
        [] { specFromYaml(YAML::Load("optimizers:\n  - name: rades\n    F: [1, 2]\n")["optimizers"][0], "s.yaml"); });
    CHECK(error.find("s.yaml (line 3)") != std::string::npos);
    CHECK(error.find("'F'") != std::string::npos);
}
