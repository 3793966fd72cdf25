// junction: the command-line tool. Subcommands live in *Command.cpp files.

#include "Commands.h"
#include "junction/framework/CrashReport.h"
#include "junction/framework/HeapPad.h"

#include <iostream>

int main(int argc, char **argv)
{
    using namespace junction::cli;
    junction::installCrashHandler(); // a dying plugin is named (docs/reliability.md)
    junction::padHeap(16u << 20);    // evaluations free and allocate again; HeapPad.h
    Context context;
    CLI::App app{"Junction " JUNCTION_VERSION ": multi-robot coordinated planning at intersections", "junction"};
    app.set_version_flag("--version", JUNCTION_VERSION);
    app.require_subcommand(1);
    app.fallthrough(); // global options (--plugin) also after the subcommand: `junction compare --plugin x.so`
    app.add_option("--plugin", context.plugins, "load optimizers/problems from this shared library (repeatable)")
        ->check(CLI::ExistingFile);
    const std::vector<Command> commands = {
        addListCommand(app, context),     addOptimizeCommand(app, context),        addBenchCommand(app, context),
        addStudyCommand(app, context),    addReportCommand(app, context),          addSolveCommand(app, context),
        addValidateCommand(app, context), addBenchEvaluationCommand(app, context), addScenarioCommand(app, context),
        addCompareCommand(app, context),  addImportCommand(app, context),          addViewCommand(app, context),
        addGenerateCommand(app, context)};
    applyConventions(app);
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError &e)
    {
        return reportParseError(app, e);
    }
    try
    {
        context.initialize();
        for (const auto &command : commands)
            command();
    }
    catch (const UsageError &e)
    {
        std::cerr << "junction: error: " << e.what() << "\n";
        return 2;
    }
    catch (const std::exception &e)
    {
        std::cerr << "junction: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
