// junction view: writes the animated plan viewer (docs/viewer.md) for one or more solutions of a
// scenario, side by side on one clock. A folder stands for every solution.json under it; a
// `junction compare` folder for the plans it wrote (plans/, one per validated run); a study folder
// for its records' best x, planned again (an evaluation is deterministic in run seed and x).

#include "Commands.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/Spec.h"
#include "junction/framework/study/CellRunner.h"
#include "junction/framework/study/Results.h"
#include "junction/framework/study/StudyRunner.h"
#include "junction/planners/ComparisonManifest.h"
#include "junction/planners/scenario/Solution.h"
#include "junction/planners/scenario/Viewer.h"
#include "junction/problems/lattice/Solve.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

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
            std::optional<std::size_t> run; // in compare and study folders: this run, not each one's best
            std::size_t runOption = 0;
        };

        /** "optimizer, seed N" from the keys solve writes, "planner, run K" from compare's, else the
            folder the file is in. */
        std::string labelOf(const planners::Solution &s, const fs::path &file)
        {
            const auto text = [&](const char *key)
            { return s.extra.contains(key) && s.extra[key].is_string() ? s.extra[key].get<std::string>() : ""; };
            if (!text("planner").empty() && s.extra.contains("run") && s.extra["run"].is_number_unsigned())
                return text("planner") + ", run " + std::to_string(s.extra["run"].get<std::size_t>());
            std::string label;
            if (s.extra.contains("optimizer") && s.extra["optimizer"].is_object() &&
                s.extra["optimizer"].contains("name") && s.extra["optimizer"]["name"].is_string())
                label = s.extra["optimizer"]["name"].get<std::string>();
            if (s.seeds.count("run"))
                label += (label.empty() ? "seed " : ", seed ") + std::to_string(s.seeds.at("run"));
            const std::string folder = fs::absolute(file).parent_path().filename().string();
            return label.empty() ? folder : folder + " (" + label + ")";
        }

        std::vector<fs::path> solutionFiles(const fs::path &folder)
        {
            std::vector<fs::path> files;
            if (fs::is_directory(folder))
                for (const auto &entry : fs::recursive_directory_iterator(folder))
                    if (entry.is_regular_file() && entry.path().filename() == "solution.json")
                        files.push_back(entry.path());
            std::sort(files.begin(), files.end());
            return files;
        }

        /** Collects the plans of the inputs, keeping those of one scenario (--scenario, else the first's). */
        class Plans
        {
        public:
            explicit Plans(const ViewOptions &o)
              : o_(o)
            {
            }

            /** The scenario plans are kept for, or empty while none is chosen. */
            const std::string &scenario() const
            {
                return scenario_;
            }
            /** Keeps the plans of this scenario from now on. */
            void keepScenario(const std::string &scenario)
            {
                scenario_ = scenario;
            }
            bool wants(const std::string &scenario) const
            {
                return scenario_.empty() || scenario == scenario_;
            }
            void add(std::string label, planners::Solution solution, const std::string &source)
            {
                if (!wants(solution.scenario.name))
                {
                    if (o_.scenario.empty())
                        std::cerr << "junction: note: " << source << " skipped: scenario " << solution.scenario.name
                                  << ", not " << scenario_ << " (choose with --scenario)\n";
                    return;
                }
                scenario_ = solution.scenario.name;
                plans_.push_back({std::move(label), std::move(solution), nullptr});
            }
            std::vector<planners::ViewerPlan> &plans()
            {
                return plans_;
            }

        private:
            const ViewOptions &o_;
            std::string scenario_ = o_.scenario;
            std::vector<planners::ViewerPlan> plans_;
        };

        /** Of several candidates per panel key, the chosen run's, or the lowest cost. */
        template <class Candidate>
        std::vector<Candidate> choose(std::vector<std::pair<std::string, Candidate>> candidates,
                                      const std::optional<std::size_t> &run)
        {
            std::vector<std::string> order;
            std::map<std::string, Candidate> chosen;
            for (auto &[key, c] : candidates)
            {
                if (run && c.run != *run)
                    continue;
                auto it = chosen.find(key);
                if (it == chosen.end())
                {
                    order.push_back(key);
                    chosen.emplace(key, std::move(c));
                }
                else if (c.cost < it->second.cost)
                    it->second = std::move(c);
            }
            std::vector<Candidate> out;
            for (const std::string &key : order)
                out.push_back(std::move(chosen.at(key)));
            return out;
        }

        /** A compare folder: the plans under plans/, per planner the best validated run (or --run). */
        void addComparison(const fs::path &folder, Plans &plans, const ViewOptions &o)
        {
            const planners::ComparisonManifest manifest =
                planners::readComparisonManifest(planners::comparisonManifestPath(folder.string()));
            struct Candidate
            {
                std::size_t run;
                double cost;
                planners::Solution solution;
                std::string label, source;
            };
            std::vector<std::pair<std::string, Candidate>> read; // planner name -> its plan
            for (const fs::path &file : solutionFiles(folder / "plans"))
            {
                planners::Solution s = planners::readSolution(file.string());
                std::string label = labelOf(s, file);
                const std::size_t run = s.extra.value("run", std::size_t(0));
                const double cost = s.cost;
                read.push_back({s.extra.value("planner", std::string()),
                                {run, cost, std::move(s), std::move(label), file.string()}});
            }
            // Scenarios and planners in the order given to compare (a planner's name is its spec as
            // given, or the planner asked for: a later position keeps it in that order).
            const auto position = [&](const std::string &planner)
            {
                for (std::size_t i = 0; i < manifest.planners.size(); ++i)
                    if (manifest.planners[i] == planner || parseSpec(manifest.planners[i]).name == planner)
                        return i;
                return manifest.planners.size();
            };
            std::stable_sort(read.begin(), read.end(),
                             [&](const auto &a, const auto &b) { return position(a.first) < position(b.first); });
            std::vector<std::pair<std::string, Candidate>> candidates;
            for (const std::string &scenario : manifest.scenarios)
            {
                if (!plans.wants(scenario))
                    continue;
                for (auto &[planner, c] : read)
                    if (c.solution.scenario.name == scenario)
                        candidates.push_back({planner, std::move(c)});
                if (plans.scenario().empty() && !candidates.empty())
                    plans.keepScenario(scenario);
            }
            const auto chosen = choose(std::move(candidates), o.run);
            if (chosen.empty())
                throw std::runtime_error(
                    "view: '" + folder.string() + "' is a comparison without a validated plan" +
                    (o.run ? " of run " + std::to_string(*o.run) : std::string()) +
                    (o.scenario.empty() ? "" : " of " + o.scenario) +
                    " (junction compare writes plans/ since this viewer; older folders have none)");
            for (const Candidate &c : chosen)
                plans.add(c.label, c.solution, c.source);
        }

        /** A study folder: per problem and optimizer the best feasible run (or --run) of the lattice
            problems of one scenario, its best x planned again and checked against the record. */
        void addStudy(const fs::path &folder, Plans &plans, const ViewOptions &o, Context &context)
        {
            const std::string results = resultsFilePath(folder.string());
            const std::vector<RunRecord> records = readResults(results).records;
            std::string instance; // StudyDefinition::instanceParameter: the run's instance (cellProblemSpec)
            if (fs::exists(studyManifestPath(folder.string())))
                instance = readManifest(studyManifestPath(folder.string())).instanceParameter;
            const auto problemSpec = [&](const RunRecord &r)
            {
                Spec spec = parseSpec(r.problem);
                if (!instance.empty())
                {
                    std::erase_if(spec.params, [&](const auto &kv) { return kv.first == instance; });
                    spec.params.emplace_back(instance, std::to_string(r.run + 1));
                }
                return spec;
            };
            struct Candidate
            {
                std::size_t run;
                double cost;
                const RunRecord *record;
                problems::LatticeRoadmapProblem *problem;
            };
            std::map<std::string, std::shared_ptr<Problem>> made; // one problem per spec
            std::vector<std::pair<std::string, Candidate>> candidates;
            std::set<std::string> keys;
            std::size_t elsewhere = 0; // feasible lattice records of other scenarios
            for (const RunRecord &r : records)
            {
                if (!r.feasible || parseSpec(r.problem).name != "lattice")
                    continue;
                const Spec spec = problemSpec(r);
                std::shared_ptr<Problem> &problem = made[toString(spec)];
                if (!problem)
                    problem = context.problems.create(spec);
                auto *lattice = dynamic_cast<problems::LatticeRoadmapProblem *>(problem.get());
                if (!lattice) // a plugin's problem named "lattice"
                    continue;
                const std::string &scenario = lattice->planner().scenario().name;
                if (plans.scenario().empty() && candidates.empty())
                    plans.keepScenario(scenario);
                if (!plans.wants(scenario))
                {
                    ++elsewhere;
                    continue;
                }
                keys.insert(r.problem);
                candidates.push_back({r.problem + "\n" + r.optimizer, {r.run, r.bestCost, &r, lattice}});
            }
            if (elsewhere > 0 && o.scenario.empty())
                std::cerr << "junction: note: " << results << ": " << elsewhere
                          << " feasible records of other scenarios left out (choose with --scenario)\n";
            std::size_t added = 0;
            for (const Candidate &c : choose(std::move(candidates), o.run))
            {
                const RunRecord &r = *c.record;
                c.problem->setRunSeed(r.problemSeed);
                problems::LatticePlan plan = c.problem->plan(r.bestX);
                const Evaluation e = c.problem->grade(plan);
                const std::string what =
                    results + ": record " + r.problem + "/" + r.optimizer + "/" + std::to_string(r.run);
                if (!e.feasible || std::abs(e.cost - r.bestCost) > 1e-9 * std::max(1.0, std::abs(r.bestCost)))
                {
                    std::ostringstream note;
                    note.precision(10);
                    note << "junction: note: " << what << " skipped: its best_x planned again costs " << e.cost
                         << ", the record says " << r.bestCost << "\n";
                    std::cerr << note.str();
                    continue;
                }
                c.problem->planner().tightenFinalRuns(plan); // as `junction solve` hands it out
                std::string label = r.optimizer + ", run " + std::to_string(r.run);
                if (keys.size() > 1)
                    label += " (" + r.problem + ")";
                plans.add(std::move(label),
                          problems::solutionOf(*c.problem, plan, r.bestX, r.metrics,
                                               {{"optimizer", {{"name", r.optimizer}, {"params", r.spec}}}}),
                          what);
                ++added;
            }
            if (added == 0)
                throw std::runtime_error("view: '" + folder.string() + "' holds no feasible lattice-problem record" +
                                         (o.run ? " of run " + std::to_string(*o.run) : std::string()) +
                                         (o.scenario.empty() ? "" : " of " + o.scenario) + " to plan again");
        }

        void run(const ViewOptions &o, Context &context)
        {
            Plans plans(o);
            bool runFolder = false; // a compare or study folder, where --run means something
            for (const std::string &input : o.inputs)
            {
                if (!fs::exists(input))
                    throw std::runtime_error("view: '" + input +
                                             "' does not exist (expected a solution.json or a folder)");
                if (fs::exists(planners::comparisonManifestPath(input)))
                {
                    runFolder = true;
                    addComparison(input, plans, o);
                }
                else if (fs::exists(resultsFilePath(input)))
                {
                    runFolder = true;
                    addStudy(input, plans, o, context);
                }
                else if (fs::is_directory(input))
                {
                    const std::vector<fs::path> files = solutionFiles(input);
                    if (files.empty())
                        throw std::runtime_error("view: no solution.json under '" + input + "'");
                    for (const fs::path &file : files)
                    {
                        planners::Solution s = planners::readSolution(file.string());
                        std::string label = labelOf(s, file);
                        plans.add(std::move(label), std::move(s), file.string());
                    }
                }
                else
                {
                    planners::Solution s = planners::readSolution(input);
                    std::string label = labelOf(s, input);
                    plans.add(std::move(label), std::move(s), input);
                }
            }
            if (o.run && !runFolder)
                throw UsageError("view: --run: applies to compare and study folders only, and no input is one");
            if (plans.plans().empty())
                throw std::runtime_error("view: no solution of scenario '" + o.scenario + "' in the inputs");
            fs::path out = o.out;
            if (out.empty())
                out = (fs::is_directory(o.inputs.front()) ? fs::path(o.inputs.front())
                                                          : fs::path(o.inputs.front()).parent_path()) /
                      "plan.html";
            const std::string &name = plans.scenario();
            writeFileAtomically(out.string(), planners::viewerPage(plans.plans(), "Junction: " + name));
            std::cout << "written      " << out.string() << " (" << plans.plans().size() << " plan"
                      << (plans.plans().size() == 1 ? "" : "s") << " of " << name << ")\n";
        }
    } // namespace

    Command addViewCommand(CLI::App &app, Context &context)
    {
        auto *cmd = app.add_subcommand("view", "Write an animated HTML viewer of solutions (solution.json files, "
                                               "folders of them, compare or study folders), side by side");
        auto o = std::make_shared<ViewOptions>();
        cmd->add_option("solutions", o->inputs, "solution.json files, folders holding them, compare or study folders")
            ->required();
        cmd->add_option("-o,--out", o->out, "the page to write (default: plan.html beside the first input)")
            ->check(outputFile());
        cmd->add_option("--scenario", o->scenario, "show only the plans of this scenario (default: the first input's)");
        auto *runOption =
            cmd->add_option("--run", o->runOption,
                            "in compare and study folders: show this run (from 0) of each planner or optimizer, "
                            "not the best one");
        return [cmd, o, runOption, &context]
        {
            if (!*cmd)
                return;
            if (runOption->count() > 0)
                o->run = o->runOption;
            run(*o, context);
        };
    }
} // namespace junction::cli
