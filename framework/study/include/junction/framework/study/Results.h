#pragma once
// Study results: one record per finished run, stored as JSON Lines (one JSON object a line) so that
// a run is durable the moment its line is flushed and a kill can damage at most the last line.
// Field names are a file contract (docs/studies.md): add fields freely, rename none.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace junction
{
    /** Error in a results file; the message names the file and line. */
    class ResultsError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    struct RunRecord
    {
        std::string problem;           // problem spec as the study wrote it: the cell's problem key
        std::string optimizer;         // optimizer label in the study: the cell's optimizer key
        std::string spec;              // the optimizer with every parameter value, "rades:F=0.7,CR=0.5,..."
        std::size_t run = 0;           // 0-based run index
        std::uint64_t seed = 0;        // optimizer seed of the run
        std::uint64_t problemSeed = 0; // Problem::setRunSeed value of the run
        std::size_t budget = 0;
        std::size_t evaluations = 0;
        double bestCost = 0.0; // +inf when no evaluation succeeded
        bool feasible = false;
        std::vector<double> bestX;
        double wallTime = 0.0;                 // seconds
        std::optional<double> cpuTime;         // seconds of the run's thread; absent in older records
        std::map<std::string, double> metrics; // of the best evaluation
        /** Best-so-far trace, run-length encoded: (k, c) means the best of the first k evaluations
            is c, until the next entry. The first entry has k = 1; one entry per improvement. */
        std::vector<std::pair<std::size_t, double>> improvements;
        /** Why the run ended before its budget when the optimizer did not choose to: "time_limit"
            (`--time-limit`); empty otherwise, and then absent from the file. */
        std::string stopped;

        /** Best of the first k evaluations (k >= 1); the final best for k >= evaluations. */
        double bestAt(std::size_t k) const;
        /** The full trace, one value per evaluation. */
        std::vector<double> trace() const;
        /** Run-length encodes a per-evaluation best-so-far trace. */
        static std::vector<std::pair<std::size_t, double>> compress(const std::vector<double> &trace);
    };

    /** What study.json beside a results file says about the study that made it. */
    struct StudyManifest
    {
        struct Optimizer
        {
            std::string label;
            std::string spec;      // as the study file wrote it
            std::string canonical; // with every parameter value
        };
        std::string name;
        std::string description;
        std::string source;                // the study file
        std::vector<std::string> problems; // problem keys in study order
        std::vector<Optimizer> optimizers; // in study order
        std::size_t runs = 0;
        std::size_t budget = 0;
        std::uint64_t seed = 0;
        // Written only when they differ from the defaults, so older study.json files read the same.
        std::string seeding = "derived";  // or "run-index" (StudySeeding)
        std::string instanceParameter;    // see StudyDefinition::instanceParameter
        std::vector<std::size_t> budgets; // per problem when one differs from `budget`, else empty
    };

    std::string toJson(const StudyManifest &manifest);
    StudyManifest readManifest(const std::string &path);

    /** One line of JSON without a newline; non-finite numbers are written as null. */
    std::string toJsonLine(const RunRecord &record);
    /** Parses one line; `where` (file:line) prefixes error messages. */
    RunRecord recordFromJson(const std::string &line, const std::string &where);

    struct ResultsFile
    {
        std::vector<RunRecord> records;
        /** Bytes of the complete lines; a shorter file size means a truncated last line. */
        std::size_t completeBytes = 0;
        bool truncatedTail = false; // the file ended in a line without its newline
    };

    /** Reads a JSON Lines results file; a missing file gives no records. A last line without its
        newline (a write cut by a kill) is ignored and flagged; any other bad line is an error. */
    ResultsFile readResults(const std::string &path);

    /** Drops a truncated last line so that appending continues on a line boundary; returns true when
        something was removed. */
    bool repairResults(const std::string &path);
} // namespace junction
