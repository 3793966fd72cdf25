#include "junction/framework/study/Study.h"

#include "junction/framework/AtomicFile.h"
#include "junction/framework/Rng.h"

#include <filesystem>
#include <map>
#include <set>
#include <yaml-cpp/yaml.h>

namespace junction
{
    namespace
    {
        const std::set<std::string> kFields = {"name", "description", "problems", "suite", "optimizers",
                                               "runs", "budget",      "seed",     "output"};

        std::string at(const std::string &source, const YAML::Node &node)
        {
            const YAML::Mark mark = node.Mark();
            return mark.line >= 0 ? source + ":" + std::to_string(mark.line + 1) : source;
        }

        [[noreturn]] void fail(const std::string &source, const YAML::Node &node, const std::string &field,
                               const std::string &what)
        {
            throw StudyError(at(source, node) + ": field '" + field + "': " + what);
        }

        std::string scalar(const std::string &source, const YAML::Node &node, const std::string &field)
        {
            if (!node.IsScalar())
                fail(source, node, field, "expected a single value");
            return node.Scalar();
        }

        std::uint64_t unsignedValue(const std::string &source, const YAML::Node &node, const std::string &field,
                                    std::uint64_t minimum)
        {
            const std::string text = scalar(source, node, field);
            std::size_t used = 0;
            std::uint64_t value = 0;
            try
            {
                if (text.empty() || text[0] == '-' || text[0] == '+')
                    throw std::invalid_argument(text);
                value = std::stoull(text, &used);
            }
            catch (const std::exception &)
            {
                used = 0;
            }
            if (used != text.size() || used == 0 || value < minimum)
                fail(source, node, field, "expected an integer >= " + std::to_string(minimum) + ", got '" + text + "'");
            return value;
        }

        std::vector<YAML::Node> sequenceOrOne(const std::string &source, const YAML::Node &node,
                                              const std::string &field)
        {
            if (node.IsScalar() || node.IsMap())
                return {node};
            if (!node.IsSequence())
                fail(source, node, field, "expected a list");
            return {node.begin(), node.end()};
        }

        /** where: the entry's location; a suite member has the location of its suite line. */
        /** A parameter value naming a file beside the study file (lattice:scenario=my-junction.yaml)
            is made that file's path, so a study runs from any working directory. */
        void resolveRelativeFiles(Spec &spec, const std::string &source)
        {
            namespace fs = std::filesystem;
            const fs::path folder = fs::path(source).parent_path();
            for (auto &[key, value] : spec.params)
            {
                std::error_code ec;
                if (value.empty() || fs::path(value).is_absolute())
                    continue;
                const fs::path candidate = folder / value;
                if (fs::is_regular_file(candidate, ec))
                    value = candidate.lexically_normal().string();
            }
        }

        StudyProblem problemEntry(const YAML::Node &node, const std::string &where, const std::string &field,
                                  const std::string &source)
        {
            StudyProblem p;
            p.where = where;
            try
            {
                p.spec = specFromYaml(node, p.where + ": field '" + field + "'");
            }
            catch (const ParamError &e)
            {
                throw StudyError(e.what());
            }
            resolveRelativeFiles(p.spec, source);
            p.key = toString(p.spec);
            return p;
        }

        /** A string spec, {name: rades, F: 0.7, label: RADES} or {label: RADES, spec: "rades:F=0.7"}. */
        StudyOptimizer optimizerEntry(const std::string &source, const YAML::Node &node)
        {
            StudyOptimizer o;
            o.where = at(source, node);
            const std::string context = o.where + ": field 'optimizers'";
            // yaml-cpp nodes are references: assigning to one would change the document, so the
            // spec's node is chosen without reassignment.
            const bool hasSpec = node.IsMap() && node["spec"];
            const bool hasLabel = node.IsMap() && node["label"];
            if (hasLabel)
                o.label = scalar(source, node["label"], "optimizers.label");
            if (hasSpec && node.size() != (hasLabel ? 2u : 1u))
                fail(source, node, "optimizers", "an entry with 'spec' takes only 'label' beside it");
            YAML::Node withoutLabel(YAML::NodeType::Map);
            if (hasLabel && !hasSpec)
                for (const auto &kv : node)
                    if (kv.first.Scalar() != "label")
                        withoutLabel[kv.first.Scalar()] = kv.second;
            try
            {
                o.spec = specFromYaml(hasSpec ? node["spec"] : (hasLabel ? withoutLabel : node), context);
            }
            catch (const ParamError &e)
            {
                throw StudyError(std::string(e.what()).find(o.where) == 0 ? e.what() : context + ": " + e.what());
            }
            return o;
        }

        /** Labels default to the registry name, or to the whole spec when a name is used twice. */
        void assignLabels(StudyDefinition &study)
        {
            std::map<std::string, int> uses;
            for (const auto &o : study.optimizers)
                ++uses[o.spec.name];
            std::set<std::string> seen;
            for (auto &o : study.optimizers)
            {
                if (o.label.empty())
                    o.label = uses[o.spec.name] == 1 ? o.spec.name : toString(o.spec);
                if (!seen.insert(o.label).second)
                    throw StudyError(o.where + ": field 'optimizers': label '" + o.label +
                                     "' is used twice; give each entry a distinct 'label'");
            }
        }
    } // namespace

    StudyDefinition parseStudy(const std::string &text, const std::string &source, const SuiteResolver &suites)
    {
        YAML::Node root;
        try
        {
            root = YAML::Load(text);
        }
        catch (const YAML::Exception &e)
        {
            throw StudyError(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
        }
        if (!root.IsMap())
            throw StudyError(source + ": a study file must be a map of fields (name, problems, optimizers, ...)");
        for (const auto &kv : root)
            if (kFields.count(kv.first.Scalar()) == 0)
            {
                std::string known;
                for (const auto &f : kFields)
                    known += (known.empty() ? "" : ", ") + f;
                throw StudyError(at(source, kv.first) + ": unknown field '" + kv.first.Scalar() +
                                 "'; expected one of " + known);
            }

        StudyDefinition study;
        study.source = source;
        study.name =
            root["name"] ? scalar(source, root["name"], "name") : std::filesystem::path(source).stem().string();
        if (root["description"])
            study.description = scalar(source, root["description"], "description");

        if (root["suite"])
            for (const auto &node : sequenceOrOne(source, root["suite"], "suite"))
            {
                const std::string suite = scalar(source, node, "suite");
                std::vector<std::string> specs;
                try
                {
                    specs = suites ? suites(suite) : std::vector<std::string>{};
                }
                catch (const std::exception &e)
                {
                    fail(source, node, "suite", e.what());
                }
                if (specs.empty())
                    fail(source, node, "suite", "suite '" + suite + "' has no problems");
                for (const auto &spec : specs)
                    study.problems.push_back(problemEntry(YAML::Node(spec), at(source, node), "suite", source));
            }
        if (root["problems"])
            for (const auto &node : sequenceOrOne(source, root["problems"], "problems"))
                study.problems.push_back(problemEntry(node, at(source, node), "problems", source));
        if (study.problems.empty())
            throw StudyError(source + ": field 'problems': the study needs at least one problem (or a 'suite')");
        std::set<std::string> keys;
        for (const auto &p : study.problems)
            if (!keys.insert(p.key).second)
                throw StudyError(p.where + ": field 'problems': '" + p.key + "' is listed twice");

        if (!root["optimizers"])
            throw StudyError(source + ": field 'optimizers' is missing");
        for (const auto &node : sequenceOrOne(source, root["optimizers"], "optimizers"))
            study.optimizers.push_back(optimizerEntry(source, node));
        assignLabels(study);

        if (!root["runs"])
            throw StudyError(source + ": field 'runs' is missing (independent runs per problem and optimizer)");
        study.runs = unsignedValue(source, root["runs"], "runs", 1);
        if (!root["budget"])
            throw StudyError(source + ": field 'budget' is missing (evaluations per run, MaxFEs)");
        study.budget = unsignedValue(source, root["budget"], "budget", 1);
        study.seed = root["seed"] ? unsignedValue(source, root["seed"], "seed", 0) : 1;
        study.output = root["output"] ? scalar(source, root["output"], "output") : "results/" + study.name;
        if (study.output.empty())
            fail(source, root["output"], "output", "expected a folder name");
        return study;
    }

    StudyDefinition loadStudy(const std::string &path, const SuiteResolver &suites)
    {
        std::string text;
        try
        {
            text = readFile(path);
        }
        catch (const std::exception &e)
        {
            throw StudyError(e.what());
        }
        return parseStudy(text, path, suites);
    }

    std::string canonicalSpec(const Registry<Optimizer> &optimizers, const Spec &spec)
    {
        ParamSet params = optimizers.parameters(spec.name);
        params.setAll(spec.params);
        const std::string values = params.toString();
        return values.empty() ? spec.name : spec.name + ":" + values;
    }

    void validateStudy(const StudyDefinition &study, const Registry<Problem> &problems,
                       const Registry<Optimizer> &optimizers)
    {
        for (const auto &p : study.problems)
            try
            {
                problems.create(p.spec);
            }
            catch (const std::exception &e)
            {
                throw StudyError(p.where + ": problem '" + p.key + "': " + e.what());
            }
        for (const auto &o : study.optimizers)
            try
            {
                optimizers.create(o.spec);
            }
            catch (const std::exception &e)
            {
                throw StudyError(o.where + ": optimizer '" + o.label + "': " + e.what());
            }
    }

    std::vector<StudyCell> studyCells(const StudyDefinition &study)
    {
        std::vector<StudyCell> cells;
        cells.reserve(study.runs * study.problems.size() * study.optimizers.size());
        for (std::size_t run = 0; run < study.runs; ++run)
            for (std::size_t p = 0; p < study.problems.size(); ++p)
                for (std::size_t o = 0; o < study.optimizers.size(); ++o)
                {
                    StudyCell cell{p, o, run, 0, 0, study.problems[p].budget ? study.problems[p].budget : study.budget};
                    if (study.seeding == StudySeeding::RunIndex)
                        cell.seed = cell.problemSeed = std::uint64_t(run) + 1;
                    else
                    {
                        const std::uint64_t problemHash = hashName(study.problems[p].key);
                        cell.seed = deriveSeed(study.seed, {problemHash, hashName(toString(study.optimizers[o].spec)),
                                                            std::uint64_t(run)});
                        cell.problemSeed = deriveSeed(study.seed, {problemHash, std::uint64_t(run)});
                    }
                    cells.push_back(cell);
                }
        return cells;
    }

    Spec cellProblemSpec(const StudyDefinition &study, const StudyCell &cell)
    {
        Spec spec = study.problems[cell.problem].spec;
        if (study.instanceParameter.empty())
            return spec;
        const std::string value = std::to_string(cell.run + 1);
        for (auto &[key, v] : spec.params)
            if (key == study.instanceParameter)
            {
                v = value;
                return spec;
            }
        spec.params.emplace_back(study.instanceParameter, value);
        return spec;
    }
} // namespace junction
