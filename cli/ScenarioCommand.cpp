// junction scenario: load a scenario (built-in name or file), print a summary, and optionally write
// its picture (SVG) and its JSON form with every default filled in.

#include "Commands.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/PngExport.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/ScenarioJson.h"
#include "junction/planners/scenario/Svg.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <ompl/util/Console.h>

namespace junction::cli
{
    namespace
    {
        double polylineLength(const std::vector<planners::Vec2> &points)
        {
            double length = 0.0;
            for (std::size_t i = 1; i < points.size(); ++i)
                length += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
            return length;
        }

        void printSummary(const planners::Scenario &s)
        {
            std::cout << s.name << ": " << s.description << "\n  file: " << s.source << "\n  map: " << s.map.width
                      << " x " << s.map.height << ", " << s.map.obstacles.size()
                      << " obstacles\n  robots: " << s.robots.size() << "\n";
            std::cout << std::fixed << std::setprecision(2);
            for (const auto &r : s.robots)
                std::cout << "    " << std::left << std::setw(6) << r.id << std::right << " start (" << r.start.x
                          << ", " << r.start.y << ", " << r.start.theta << ")  goal (" << r.goal.x << ", " << r.goal.y
                          << ", " << r.goal.theta << ")  reference " << polylineLength(r.reference) << " long, "
                          << r.reference.size() << " points" << (r.referenceComputed ? " (planned)" : "") << "\n";
            std::cout << std::defaultfloat;
        }
    } // namespace

    Command addScenarioCommand(CLI::App &app, Context &)
    {
        auto *cmd =
            app.add_subcommand("scenario", "Load and check a scenario; print it, draw it (SVG), write its JSON");
        struct Options
        {
            std::string scenario, svg, json;
            double pixels = 600.0;
        };
        auto o = std::make_shared<Options>();
        cmd->add_option("scenario", o->scenario, "built-in name (see `junction list scenarios`) or scenario file")
            ->required();
        cmd->add_option("--svg", o->svg, "write a picture: map, references, starts (filled), goals (outlined)")
            ->check(outputFile());
        cmd->add_option("--json", o->json, "write the scenario as JSON with every default filled in")
            ->check(outputFile());
        cmd->add_option("--pixels", o->pixels, "size of the picture's larger side in pixels")
            ->check(between(50.0, 10000.0));
        return [cmd, o]
        {
            if (!*cmd)
                return;
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN); // reference planning would print progress
            const planners::Scenario s = planners::resolveScenario(o->scenario, planners::referencePlanner());
            printSummary(s);
            if (!o->svg.empty())
            {
                planners::drawScenario(s, o->pixels).save(o->svg);
                const bool png = writePngBeside(o->svg);
                std::cout << "wrote " << o->svg << (png ? " (and a PNG beside it)" : "") << "\n";
            }
            if (!o->json.empty())
            {
                writeFileAtomically(o->json, planners::scenarioToJson(s).dump(2) + "\n");
                std::cout << "wrote " << o->json << "\n";
            }
        };
    }
} // namespace junction::cli
