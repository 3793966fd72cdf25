// docs/scenarios.md "Your own intersection" and "From CommonRoad": the files and commands of each
// section, run as written in an empty folder, each must succeed.

#include "CommandRunner.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

using junction::test::runJunction;

namespace
{
    struct DocSection
    {
        std::vector<std::pair<std::string, std::string>> files; // ```yaml file=NAME blocks
        std::vector<std::string> commands;                      // lines of ```sh blocks
    };

    DocSection readSection(const std::string &path, const std::string &heading)
    {
        std::ifstream in(path);
        DocSection out;
        bool inside = false;
        std::string fence, file, text;
        for (std::string line; std::getline(in, line);)
        {
            if (line.rfind("## ", 0) == 0)
                inside = line == "## " + heading;
            if (!inside)
                continue;
            if (fence.empty() && line.rfind("```", 0) == 0)
            {
                fence = line.substr(3);
                const auto at = fence.find("file=");
                file = at == std::string::npos ? "" : fence.substr(at + 5);
                text.clear();
                continue;
            }
            if (!fence.empty() && line == "```")
            {
                if (!file.empty())
                    out.files.emplace_back(file, text);
                fence.clear();
                continue;
            }
            if (fence.rfind("sh", 0) == 0 && line.rfind("junction ", 0) == 0)
                out.commands.push_back(line.substr(9));
            else if (!fence.empty())
                text += line + "\n";
        }
        return out;
    }
    /** Runs every command of the section with `dir` as the working folder; each must succeed. */
    void runCommandsIn(const std::filesystem::path &dir, const DocSection &section)
    {
        const auto previous = std::filesystem::current_path();
        std::filesystem::current_path(dir);
        for (const std::string &command : section.commands)
        {
            INFO("junction " << command);
            const auto r = runJunction(command);
            INFO(r.out << r.err);
            CHECK(r.exitCode == 0);
        }
        std::filesystem::current_path(previous);
    }
} // namespace

TEST_CASE("docs: the commands of 'Your own intersection' run as written", "[cli][docs]")
{
    const DocSection section =
        readSection(std::string(JUNCTION_SOURCE_DIR) + "/docs/scenarios.md", "Your own intersection");
    REQUIRE(section.files.size() == 2);
    REQUIRE(section.commands.size() >= 8);
    const std::filesystem::path dir = junction::test::scratchFolder("docs-own-intersection");
    for (const auto &[name, text] : section.files)
        std::ofstream(dir / name) << text;
    runCommandsIn(dir, section);
    CHECK(std::filesystem::exists(dir / "my-solve/solution.json"));
    CHECK(junction::test::fileLines((dir / "my-results/results.jsonl").string()).size() == 6);
    CHECK(std::filesystem::exists(dir / "my-compare/report.md"));

    // From another working directory the study still finds the scenario beside the study file.
    const auto elsewhere = runJunction("study " + (dir / "my-study.yaml").string() + " -o " + (dir / "again").string());
    INFO(elsewhere.err);
    CHECK(elsewhere.exitCode == 0);
    CHECK(junction::test::fileLines((dir / "again/results.jsonl").string()).size() == 6);
}

TEST_CASE("docs: the commands of 'From CommonRoad' run as written", "[cli][docs]")
{
    const DocSection section = readSection(std::string(JUNCTION_SOURCE_DIR) + "/docs/scenarios.md", "From CommonRoad");
    REQUIRE(section.commands.size() == 3);
    // The section imports the CommonRoad file it names from the working folder; the test copies it
    // there from the BSD-licensed files the project develops against.
    const std::filesystem::path source = "/work/shared/commonroad/ZAM_Intersection-1_1_T-1.xml";
    if (!std::filesystem::exists(source))
    {
        WARN("skipped: " << source << " is absent");
        return;
    }
    const std::filesystem::path dir = junction::test::scratchFolder("docs-commonroad");
    std::filesystem::copy_file(source, dir / source.filename());
    runCommandsIn(dir, section);
    CHECK(std::filesystem::exists(dir / "zam-6.yaml"));
    CHECK(std::filesystem::exists(dir / "zam-6/solution.json"));
    CHECK(std::filesystem::exists(dir / "zam-6b/solution.json"));
}
