// junction view: writes the animated plan viewer (docs/viewer.md) for one or more solutions of a
// scenario; a folder stands for every solution.json under it, shown side by side on one clock.

#include "Commands.h"
#include "junction/framework/AtomicFile.h"
#include "junction/planners/scenario/Solution.h"
#include "junction/planners/scenario/Viewer.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace junction::cli
{
    namespace
    {
        namespace fs = std::filesystem;

        struct ViewOptions
        {
            std::vector<std::string> inputs;
            std::string out;
            std::string scenario;
        };

        /** "optimizer, seed N" from the keys solve writes, else the folder the file is in. */
        std::string labelOf(const planners::Solution &s, const fs::path &file)
        {
            std::string label;
            if (s.extra.contains("optimizer") && s.extra["optimizer"].is_object() &&
                s.extra["optimizer"].contains("name") && s.extra["optimizer"]["name"].is_string())
                label = s.extra["optimizer"]["name"].get<std::string>();
            if (s.seeds.count("run"))
                label += (label.empty() ? "seed " : ", seed ") + std::to_string(s.seeds.at("run"));
            const std::string folder = fs::absolute(file).parent_path().filename().string();
            return label.empty() ? folder : folder + " (" + label + ")";
        }

        std::vector<fs::path> solutionFiles(const std::string &input)
        {
            if (!fs::exists(input))
                throw std::runtime_error("view: '" + input + "' does not exist (expected a solution.json or a folder)");
            if (!fs::is_directory(input))
                return {input};
            std::vector<fs::path> files;
            for (const auto &entry : fs::recursive_directory_iterator(input))
                if (entry.is_regular_file() && entry.path().filename() == "solution.json")
                    files.push_back(entry.path());
            std::sort(files.begin(), files.end());
            if (files.empty())
                throw std::runtime_error("view: no solution.json under '" + input + "'");
            return files;
        }

        void run(const ViewOptions &o)
        {
            std::vector<planners::ViewerPlan> plans;
            for (const std::string &input : o.inputs)
                for (const fs::path &file : solutionFiles(input))
                {
                    planners::Solution solution = planners::readSolution(file.string());
                    if (!o.scenario.empty() && solution.scenario.name != o.scenario)
                        continue;
                    if (!plans.empty() && solution.scenario.name != plans.front().solution.scenario.name)
                    {
                        std::cerr << "junction: note: " << file.string() << " skipped: scenario "
                                  << solution.scenario.name << ", not " << plans.front().solution.scenario.name
                                  << " (choose with --scenario)\n";
                        continue;
                    }
                    plans.push_back({labelOf(solution, file), std::move(solution), nullptr});
                }
            if (plans.empty())
                throw std::runtime_error("view: no solution of scenario '" + o.scenario + "' in the inputs");
            fs::path out = o.out;
            if (out.empty())
                out = (fs::is_directory(o.inputs.front()) ? fs::path(o.inputs.front())
                                                          : fs::path(o.inputs.front()).parent_path()) /
                      "plan.html";
            const std::string &name = plans.front().solution.scenario.name;
            writeFileAtomically(out.string(), planners::viewerPage(plans, "Junction: " + name));
            std::cout << "written      " << out.string() << " (" << plans.size() << " plan"
                      << (plans.size() == 1 ? "" : "s") << " of " << name << ")\n";
        }
    } // namespace

    Command addViewCommand(CLI::App &app, Context &)
    {
        auto *cmd = app.add_subcommand(
            "view", "Write an animated HTML viewer of solutions (files or folders of solution.json), side by side");
        auto o = std::make_shared<ViewOptions>();
        cmd->add_option("solutions", o->inputs, "solution.json files or folders holding them")->required();
        cmd->add_option("-o,--out", o->out, "the page to write (default: plan.html beside the first input)");
        cmd->add_option("--scenario", o->scenario, "show only the solutions of this scenario");
        return [cmd, o]
        {
            if (*cmd)
                run(*o);
        };
    }
} // namespace junction::cli
