#pragma once
// Each subcommand adds itself to the CLI11 app; the returned function runs it after parsing.

#include "Context.h"

#include <CLI/CLI.hpp>
#include <functional>

namespace junction::cli
{
    using Command = std::function<void()>;

    // Validators for every option (OptionChecks.cpp), their messages as people write ranges:
    // "--jobs: must be >= 1, got 0". No option uses CLI11's Range/PositiveNumber.
    CLI::Validator atLeast(long long lowest);
    CLI::Validator positiveInteger(); // atLeast(1)
    CLI::Validator between(double lowest, double highest);
    CLI::Validator positiveNumber();
    CLI::Validator nonNegativeNumber();
    /** Output paths, checked at parsing, before any work: the folder (outputFolder) or the file's
        folder (outputFile) is writable or can be created in a writable folder; nothing is created
        yet. The message names the option. */
    CLI::Validator outputFolder();
    CLI::Validator outputFile();

    /** UsageError when `key` is set both in a --problem spec (its parameters) and by `option`. */
    void rejectTwice(const std::string &problemSpec, const std::string &key, const std::string &option,
                     bool optionGiven);

    /** After every subcommand is added: unsigned options refuse negative values. */
    void applyConventions(CLI::App &app);
    /** Prints a parse error as "junction solve: error: unknown option '--seeed'; did you mean
        '--seed'?" and returns the exit code: 0 for --help and --version, else 2. */
    int reportParseError(CLI::App &app, const CLI::ParseError &e);

    Command addListCommand(CLI::App &app, Context &context);
    Command addOptimizeCommand(CLI::App &app, Context &context);
    Command addBenchCommand(CLI::App &app, Context &context);
    /** `bench scale`, under the `bench` command. */
    Command addBenchScaleCommand(CLI::App &bench, Context &context);
    Command addStudyCommand(CLI::App &app, Context &context);
    Command addReportCommand(CLI::App &app, Context &context);
    Command addSolveCommand(CLI::App &app, Context &context);
    Command addValidateCommand(CLI::App &app, Context &context);
    Command addBenchEvaluationCommand(CLI::App &app, Context &context);
    Command addCompareCommand(CLI::App &app, Context &context);
    Command addScenarioCommand(CLI::App &app, Context &context);
    Command addImportCommand(CLI::App &app, Context &context);
    Command addViewCommand(CLI::App &app, Context &context);
    Command addGenerateCommand(CLI::App &app, Context &context);
} // namespace junction::cli
