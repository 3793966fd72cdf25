#pragma once
// Each subcommand adds itself to the CLI11 app; the returned function runs it after parsing.

#include "Context.h"

#include <CLI/CLI.hpp>
#include <functional>

namespace junction::cli
{
    using Command = std::function<void()>;

    /** Accepts integers >= 1, with a message a user can act on. */
    CLI::Validator positiveInteger();

    Command addListCommand(CLI::App &app, Context &context);
    Command addOptimizeCommand(CLI::App &app, Context &context);
    Command addBenchCommand(CLI::App &app, Context &context);
    Command addStudyCommand(CLI::App &app, Context &context);
    Command addReportCommand(CLI::App &app, Context &context);
    Command addSolveCommand(CLI::App &app, Context &context);
    Command addValidateCommand(CLI::App &app, Context &context);
    Command addBenchEvaluationCommand(CLI::App &app, Context &context);
    Command addCompareCommand(CLI::App &app, Context &context);
    Command addScenarioCommand(CLI::App &app, Context &context);
    Command addViewCommand(CLI::App &app, Context &context);
    Command addGenerateCommand(CLI::App &app, Context &context);
} // namespace junction::cli
