// junction import commonroad: a CommonRoad XML file -> a Junction scenario file (JSON, which is YAML).

#include "Commands.h"
#include "junction/framework/AtomicFile.h"
#include "junction/planners/scenario/CommonRoad.h"
#include "junction/planners/scenario/ScenarioJson.h"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace junction::cli
{
    Command addImportCommand(CLI::App &app, Context &)
    {
        auto *cmd = app.add_subcommand("import", "Convert a map from another format into a scenario file");
        cmd->require_subcommand(1);
        auto *commonroad =
            cmd->add_subcommand("commonroad", "CommonRoad XML: robots queued on an intersection's incoming lanes");
        struct Options
        {
            std::string file, out, movements;
            planners::CommonRoadImport import;
        };
        auto o = std::make_shared<Options>();
        commonroad->add_option("file", o->file, "CommonRoad file (.xml)")->required()->check(CLI::ExistingFile);
        commonroad->add_option("--robots", o->import.robots, "robots to place")
            ->capture_default_str()
            ->check(positiveInteger());
        commonroad->add_option("--seed", o->import.seed, "seed of the choice of movements")->capture_default_str();
        commonroad->add_option("--movements", o->movements, "movements to draw from, e.g. left,straight (default all)");
        commonroad->add_option("-o,--out", o->out, "scenario file to write (default: print to stdout)")
            ->check(outputFile());
        return [commonroad, o]
        {
            if (!*commonroad)
                return;
            std::stringstream list(o->movements);
            for (std::string m; std::getline(list, m, ',');)
                o->import.movements.push_back(m);
            const auto started = std::chrono::steady_clock::now();
            const planners::Scenario s = planners::importCommonRoad(o->file, o->import);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            const std::string text = planners::scenarioToJson(s).dump(1) + "\n";
            if (o->out.empty())
            {
                std::cout << text;
                return;
            }
            writeFileAtomically(o->out, text);
            std::cout << std::setprecision(3) << "wrote " << o->out << ": " << s.description << "; map " << s.map.width
                      << " x " << s.map.height << ", " << s.map.obstacles.size() << " obstacles, " << s.robots.size()
                      << " robots (" << seconds << " s)\n";
        };
    }
} // namespace junction::cli
