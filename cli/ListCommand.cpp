#include "Commands.h"
#include "junction/planners/scenario/Scenario.h"

#include <iomanip>
#include <iostream>

namespace junction::cli
{
    namespace
    {
        /** Built-in scenarios in suite order; --verbose adds the file. */
        void listScenarios(bool verbose)
        {
            const auto infos = planners::builtinScenarios();
            std::size_t width = 0;
            for (const auto &info : infos)
                width = std::max(width, info.name.size());
            std::string path;
            for (const auto &dir : planners::scenarioSearchPath())
                path += (path.empty() ? "" : ":") + dir;
            std::cout << "scenarios (" << path << "):\n";
            for (const auto &info : infos)
            {
                std::cout << "  " << std::left << std::setw(static_cast<int>(width) + 2) << info.name
                          << info.description << "\n";
                if (verbose)
                    std::cout << "  " << std::string(width + 2, ' ') << info.path << "\n";
            }
        }
    } // namespace

    Command addListCommand(CLI::App &app, Context &context)
    {
        auto *cmd =
            app.add_subcommand("list", "List registered optimizers, problems or planners, or the built-in scenarios");
        auto what = std::make_shared<std::string>();
        auto verbose = std::make_shared<bool>(false);
        cmd->add_option("what", *what, "optimizers | problems | planners | scenarios")
            ->required()
            ->check(CLI::IsMember({"optimizers", "problems", "planners", "scenarios"}));
        cmd->add_flag("-v,--verbose", *verbose, "also show every parameter with its default, range and help");
        return [cmd, what, verbose, &context]
        {
            if (!*cmd)
                return;
            if (*what == "optimizers")
                std::cout << "optimizers:\n" << listing(context.optimizers, *verbose);
            else if (*what == "planners")
                std::cout << "planners:\n" << listing(context.planners, *verbose);
            else if (*what == "scenarios")
                listScenarios(*verbose);
            else
                std::cout << "problems:\n" << listing(context.problems, *verbose);
        };
    }
} // namespace junction::cli
