// junction generate grid: a road network of four-way crosses as a scenario file.

#include "Commands.h"
#include "junction/framework/AtomicFile.h"
#include "junction/planners/scenario/GridScenario.h"
#include "junction/planners/scenario/Scenario.h"

#include <iostream>

namespace junction::cli
{
    Command addGenerateCommand(CLI::App &app, Context &)
    {
        auto *cmd = app.add_subcommand("generate", "Write a generated scenario file");
        cmd->require_subcommand(1);
        auto *grid = cmd->add_subcommand(
            "grid",
            "A grid of four-way crosses (two-lane roads, right-hand traffic) with robots queued on every entry");
        struct Options
        {
            planners::GridOptions grid;
            std::string output;
        };
        auto o = std::make_shared<Options>();
        grid->add_option("--rows", o->grid.rows, "rows of crosses (1 to 8)")
            ->capture_default_str()
            ->check(positiveInteger());
        grid->add_option("--cols", o->grid.cols, "columns of crosses (1 to 8)")
            ->capture_default_str()
            ->check(positiveInteger());
        grid->add_option("--robots", o->grid.robots,
                         "robots, queued on the entries in turn (at most 24 per cross row and column)")
            ->required()
            ->check(positiveInteger());
        grid->add_option("--seed", o->grid.seed, "seed of the exits and crossing roads the robots take")
            ->capture_default_str();
        grid->add_option("--name", o->grid.name, "scenario name (default grid-<rows>x<cols>-<robots>[-s<seed>])");
        grid->add_option("-o,--output", o->output, "scenario file to write (default: standard output)");
        return [grid, o]
        {
            if (!*grid)
                return;
            std::string text;
            try
            {
                text = planners::gridScenarioText(o->grid);
            }
            catch (const planners::GridOptionsError &e)
            {
                throw UsageError("generate grid: --" + std::string(e.what()));
            }
            // Parsed back so that a generated file is a checked scenario (poses, references, map).
            const planners::Scenario s =
                planners::parseScenario(text, o->output.empty() ? "generated grid" : o->output);
            if (o->output.empty())
            {
                std::cout << text;
                return;
            }
            writeFileAtomically(o->output, text);
            std::cerr << "wrote " << o->output << ": " << s.name << ", " << s.robots.size() << " robots, "
                      << s.map.width << " x " << s.map.height << " map\n";
        };
    }
} // namespace junction::cli
