// The CLI's conventions, in one place that every subcommand gets (docs/architecture.md, the cli row; docs/scenarios.md
// shows them in use): validators with messages people write, output paths checked before any work, and the one handler
// of parse errors (exit 2, "did you mean").

#include "Commands.h"
#include "junction/framework/Spec.h"
#include "junction/framework/Suggest.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace junction::cli
{
    namespace
    {
        std::string formatNumber(double v)
        {
            std::ostringstream out;
            out << v;
            return out.str();
        }

        bool parseNumber(const std::string &text, double &value)
        {
            std::size_t used = 0;
            try
            {
                value = std::stod(text, &used);
            }
            catch (const std::exception &)
            {
                return false;
            }
            return used == text.size() && std::isfinite(value);
        }

        bool parseInteger(const std::string &text, long long &value)
        {
            std::size_t used = 0;
            try
            {
                value = std::stoll(text, &used);
            }
            catch (const std::exception &)
            {
                return false;
            }
            return used == text.size();
        }

        /** The folder exists and is writable, or its nearest existing ancestor is a writable folder
            (so that the command can create it). Nothing is created: a run that fails later leaves
            no empty folder behind. */
        std::string checkWritableFolder(const std::filesystem::path &folder)
        {
            namespace fs = std::filesystem;
            std::error_code ec;
            fs::path existing = fs::absolute(folder, ec).lexically_normal();
            while (!existing.empty() && !fs::exists(existing, ec) && existing != existing.parent_path())
                existing = existing.parent_path();
            if (!fs::is_directory(existing, ec))
                return "cannot create the folder '" + folder.string() + "': '" + existing.string() +
                       "' is not a folder";
            // access() says yes to root everywhere (even in /proc): a probe folder proves it.
            const fs::path probe = existing / (".junction-write-check-" + std::to_string(::getpid()));
            if (!fs::create_directory(probe, ec))
                return existing == fs::absolute(folder, ec).lexically_normal()
                           ? "the folder '" + folder.string() + "' is not writable"
                           : "cannot create the folder '" + folder.string() + "': '" + existing.string() +
                                 "' is not writable";
            fs::remove(probe, ec);
            return {};
        }

        std::vector<std::string> optionNames(const CLI::App &app)
        {
            std::vector<std::string> names;
            for (const CLI::Option *opt : app.get_options())
            {
                for (const auto &l : opt->get_lnames())
                    names.push_back("--" + l);
                for (const auto &s : opt->get_snames())
                    names.push_back("-" + s);
            }
            return names;
        }

        std::vector<std::string> subcommandNames(const CLI::App &app)
        {
            std::vector<std::string> names;
            for (const CLI::App *sub : app.get_subcommands([](const CLI::App *) { return true; }))
                names.push_back(sub->get_name());
            return names;
        }

        /** A leading '-' on an unsigned option: CLI11 would wrap -1 to 2^64-1. */
        CLI::Validator nonNegative()
        {
            return CLI::Validator(
                [](std::string &value) -> std::string
                {
                    if (!value.empty() && value[0] == '-')
                        return "must be >= 0, got " + value;
                    return {};
                },
                "", "NONNEGATIVE");
        }
    } // namespace

    CLI::Validator atLeast(long long lowest)
    {
        return CLI::Validator(
            [lowest](std::string &value) -> std::string
            {
                long long v = 0;
                if (!parseInteger(value, v))
                    return "expected an integer, got '" + value + "'";
                if (v < lowest)
                    return "must be >= " + std::to_string(lowest) + ", got " + value;
                return {};
            },
            ">= " + std::to_string(lowest));
    }

    CLI::Validator positiveInteger()
    {
        return atLeast(1);
    }

    CLI::Validator between(double lowest, double highest)
    {
        return CLI::Validator(
            [lowest, highest](std::string &value) -> std::string
            {
                double v = 0.0;
                if (!parseNumber(value, v))
                    return "expected a number, got '" + value + "'";
                if (v < lowest || v > highest)
                    return "must be between " + formatNumber(lowest) + " and " + formatNumber(highest) + ", got " +
                           value;
                return {};
            },
            formatNumber(lowest) + " to " + formatNumber(highest));
    }

    namespace
    {
        /** Numbers above `lowest` (or equal to it when `inclusive`). */
        CLI::Validator numberFrom(double lowest, bool inclusive)
        {
            const std::string bound = (inclusive ? ">= " : "> ") + formatNumber(lowest);
            return CLI::Validator(
                [lowest, inclusive, bound](std::string &value) -> std::string
                {
                    double v = 0.0;
                    if (!parseNumber(value, v))
                        return "expected a number, got '" + value + "'";
                    if (inclusive ? v < lowest : v <= lowest)
                        return "must be " + bound + ", got " + value;
                    return {};
                },
                bound);
        }
    } // namespace

    CLI::Validator positiveNumber()
    {
        return numberFrom(0.0, false);
    }

    CLI::Validator nonNegativeNumber()
    {
        return numberFrom(0.0, true);
    }

    CLI::Validator outputFolder()
    {
        return CLI::Validator([](std::string &value) -> std::string
                              { return value.empty() ? "expected a folder" : checkWritableFolder(value); },
                              "FOLDER");
    }

    CLI::Validator outputFile()
    {
        return CLI::Validator(
            [](std::string &value) -> std::string
            {
                namespace fs = std::filesystem;
                if (value.empty())
                    return "expected a file name";
                std::error_code ec;
                const fs::path file(value);
                if (fs::is_directory(file, ec))
                    return "'" + value + "' is a folder, expected a file";
                const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
                if (std::string why = checkWritableFolder(folder); !why.empty())
                    return why;
                if (fs::exists(file, ec) && ::access(file.c_str(), W_OK) != 0)
                    return "the file '" + value + "' is not writable";
                return {};
            },
            "FILE");
    }

    void rejectTwice(const std::string &problemSpec, const std::string &key, const std::string &option,
                     bool optionGiven)
    {
        if (!optionGiven || problemSpec.empty())
            return;
        for (const auto &[k, v] : parseSpec("lattice:" + problemSpec).params)
            if (k == key)
                throw UsageError("--problem " + key + "=" + v + " and " + option + " both set the " + key +
                                 "; give it once");
    }

    void applyConventions(CLI::App &app)
    {
        for (CLI::App *sub : app.get_subcommands([](const CLI::App *) { return true; }))
            applyConventions(*sub);
        for (CLI::Option *opt : app.get_options())
            if (opt->get_type_name() == "UINT")
                opt->check(nonNegative());
    }

    int reportParseError(CLI::App &app, const CLI::ParseError &e)
    {
        if (e.get_exit_code() == 0) // --help, --version
            return app.exit(e);
        // The subcommand being parsed: the deepest one that was given.
        CLI::App *at = &app;
        while (!at->get_subcommands().empty())
            at = at->get_subcommands().front();
        std::string command = "junction";
        for (const CLI::App *a = at; a != &app && a != nullptr; a = a->get_parent())
            command.insert(8, " " + a->get_name());
        std::string message = e.what();
        std::vector<std::string> extras = at->remaining();
        if (extras.empty())
            extras = app.remaining();
        if (!extras.empty())
        {
            const std::string &word = extras.front();
            if (at == &app && (word.empty() || word[0] != '-'))
            {
                const std::string hint = didYouMean(word, subcommandNames(app));
                message = "unknown command '" + word + "'" + (hint.empty() ? "" : hint);
            }
            else if (!word.empty() && word[0] == '-')
            {
                std::vector<std::string> names = optionNames(*at);
                if (at != &app)
                    for (const auto &n : optionNames(app))
                        names.push_back(n);
                const std::string name = word.substr(0, word.find('='));
                message = "unknown option '" + name + "'" + didYouMean(name, names);
            }
            else
                message = "unexpected argument '" + word + "'";
        }
        else if (at == &app && dynamic_cast<const CLI::RequiredError *>(&e) != nullptr &&
                 std::string(e.what()).find("subcommand") != std::string::npos)
            message = "a command is required";
        std::cerr << command << ": error: " << message << "\nRun '" << command << " --help' for more information.\n";
        return 2;
    }
} // namespace junction::cli
