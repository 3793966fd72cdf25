#pragma once
// Study files: which problems, which optimizers (with parameters), how many independent runs, the
// evaluation budget, the master seed and the output folder. Format: docs/studies.md.

#include "junction/framework/Optimizer.h"
#include "junction/framework/Problem.h"
#include "junction/framework/Registry.h"
#include "junction/framework/Spec.h"

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace junction
{
    /** Error in a study file; the message names the file, the line and the field. */
    class StudyError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    struct StudyProblem
    {
        Spec spec;
        std::string key;        // toString(spec): the problem's name in records and reports
        std::string where;      // "file:line" of its entry, for messages
        std::size_t budget = 0; // evaluations per run on this problem; 0: the study's budget
    };

    /** How a cell's seeds are chosen. */
    enum class StudySeeding
    {
        /** From the master seed and the cell (see StudyCell): the rule of study files. */
        Derived,
        /** Run r gets optimizer seed r + 1 and problem seed r + 1 whatever the master seed: the rule
            of `junction bench optimizers` ("run k uses seed k"), so its figures stay comparable. */
        RunIndex,
    };

    struct StudyOptimizer
    {
        Spec spec;
        std::string label; // unique name in records and reports ("RADES", "rades-q2", ...)
        std::string where;
    };

    struct StudyDefinition
    {
        std::string name;
        std::string description;
        std::string source; // the file it was read from
        std::vector<StudyProblem> problems;
        std::vector<StudyOptimizer> optimizers;
        std::size_t runs = 0;
        std::size_t budget = 0;
        std::uint64_t seed = 0;
        std::string output; // results folder (relative paths are relative to the working directory)
        StudySeeding seeding = StudySeeding::Derived;
        /** When set, run r creates its problem with this parameter = r + 1 (bench: `instance`, so run
            k is problem instance k); else every run uses the spec as written and an instance varies
            only through Problem::setRunSeed. */
        std::string instanceParameter;
    };

    /** Expands a suite name (`suite: paper`) into problem specs; throws StudyError for an unknown suite. */
    using SuiteResolver = std::function<std::vector<std::string>(const std::string &suite)>;

    StudyDefinition parseStudy(const std::string &text, const std::string &source, const SuiteResolver &suites);
    StudyDefinition loadStudy(const std::string &path, const SuiteResolver &suites);

    /** Creates every problem and optimizer of the study once, so that an unknown name or a bad
        parameter fails before any run starts, with the entry's file and line in the message. */
    void validateStudy(const StudyDefinition &study, const Registry<Problem> &problems,
                       const Registry<Optimizer> &optimizers);

    /** The optimizer with every parameter value filled in: "rades:F=0.7,CR=0.5,...". */
    std::string canonicalSpec(const Registry<Optimizer> &optimizers, const Spec &spec);

    /** One (problem, optimizer, run) cell and its seeds. With StudySeeding::Derived the optimizer
        seed is deriveSeed(master, {hashName(problem key), hashName(optimizer spec text), run}) and the
        problem seed deriveSeed(master, {hashName(problem key), run}), common to all optimizers, so
        each run index sees the same problem instance whichever optimizer runs it. */
    struct StudyCell
    {
        std::size_t problem = 0;   // index into StudyDefinition::problems
        std::size_t optimizer = 0; // index into StudyDefinition::optimizers
        std::size_t run = 0;
        std::uint64_t seed = 0;
        std::uint64_t problemSeed = 0;
        std::size_t budget = 0; // the problem's budget, else the study's
    };

    /** Every cell, run-major (all cells of run 0 first), so a study stopped early has balanced runs. */
    std::vector<StudyCell> studyCells(const StudyDefinition &study);

    /** The spec the cell's problem is created from: the problem's, with the study's instance
        parameter set to run + 1 when it has one. */
    Spec cellProblemSpec(const StudyDefinition &study, const StudyCell &cell);
} // namespace junction
