#include "StudyTesting.h"
#include "junction/framework/AtomicFile.h"
#include "junction/framework/study/Results.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <limits>

using namespace junction;
using junction::test::ScratchDir;

namespace
{
    const double kInf = std::numeric_limits<double>::infinity();

    RunRecord sample()
    {
        RunRecord r;
        r.problem = "sphere:dim=2";
        r.optimizer = "RADES";
        r.spec = "rades:F=0.7,CR=0.5";
        r.run = 3;
        r.seed = 18446744073709551557ull; // needs all 64 bits
        r.problemSeed = 12345;
        r.budget = 10;
        r.evaluations = 10;
        r.bestCost = 0.1 + 0.2; // not a short decimal: must round-trip exactly
        r.feasible = true;
        r.bestX = {1.0 / 3.0, -2.5};
        r.wallTime = 0.25;
        r.metrics = {{"makespan", 40.5}, {"undefined", std::nan("")}};
        r.improvements = RunRecord::compress({kInf, kInf, 7.0, 7.0, 5.0, 5.0, 5.0, 5.0, 5.0, 0.1 + 0.2});
        return r;
    }
} // namespace

TEST_CASE("the best-so-far trace is run-length encoded without loss", "[studies][results]")
{
    const RunRecord r = sample();
    using Entry = std::pair<std::size_t, double>;
    CHECK(r.improvements == std::vector<Entry>{{1, kInf}, {3, 7.0}, {5, 5.0}, {10, 0.1 + 0.2}});
    CHECK(r.trace() == std::vector<double>{kInf, kInf, 7.0, 7.0, 5.0, 5.0, 5.0, 5.0, 5.0, 0.1 + 0.2});
    CHECK(r.bestAt(1) == kInf);
    CHECK(r.bestAt(4) == 7.0);
    CHECK(r.bestAt(9) == 5.0);
    CHECK(r.bestAt(100) == 0.1 + 0.2);
}

TEST_CASE("a record survives a JSON line round trip, infinities included", "[studies][results]")
{
    const RunRecord r = sample();
    const std::string line = toJsonLine(r);
    CHECK(line.find('\n') == std::string::npos);
    CHECK(line.rfind("{\"problem\":\"sphere:dim=2\",\"optimizer\":\"RADES\"", 0) == 0); // documented order
    const RunRecord back = recordFromJson(line, "t:1");
    CHECK(back.problem == r.problem);
    CHECK(back.optimizer == r.optimizer);
    CHECK(back.spec == r.spec);
    CHECK(back.run == r.run);
    CHECK(back.seed == r.seed);
    CHECK(back.problemSeed == r.problemSeed);
    CHECK(back.bestCost == r.bestCost);
    CHECK(back.bestX == r.bestX);
    CHECK(back.metrics.at("makespan") == 40.5);
    CHECK(std::isnan(back.metrics.at("undefined")));
    CHECK(back.improvements == r.improvements);
    CHECK(toJsonLine(back) == line);

    RunRecord failed = r;
    failed.bestCost = kInf;
    failed.feasible = false;
    CHECK(recordFromJson(toJsonLine(failed), "t:2").bestCost == kInf);
}

TEST_CASE("malformed records are rejected with the file and line", "[studies][results]")
{
    CHECK_THROWS_WITH(recordFromJson("{\"problem\": 1}", "r.jsonl:4"), Catch::Contains("r.jsonl:4: field 'problem'"));
    CHECK_THROWS_WITH(recordFromJson("[1, 2]", "r.jsonl:5"),
                      Catch::Contains("r.jsonl:5: a record must be a JSON object"));
    CHECK_THROWS_WITH(recordFromJson("{oops", "r.jsonl:6"), Catch::Contains("r.jsonl:6: not a JSON record"));
    std::string line = toJsonLine(sample());
    const auto at = line.find("\"trace\":[[1,");
    REQUIRE(at != std::string::npos);
    line.replace(at, 12, "\"trace\":[[2,");
    CHECK_THROWS_WITH(recordFromJson(line, "r.jsonl:7"), Catch::Contains("must start at evaluation 1"));
}

TEST_CASE("a truncated last line is ignored on reading and dropped by repair", "[studies][results]")
{
    ScratchDir dir("results");
    const std::string path = dir.file("results.jsonl");
    CHECK(readResults(path).records.empty()); // a missing file is an empty study
    CHECK_FALSE(repairResults(path));

    RunRecord a = sample(), b = sample();
    b.run = 4;
    appendLineDurably(path, toJsonLine(a));
    const std::string full = readFile(path);
    const std::string second = toJsonLine(b);
    {
        std::ofstream out(path, std::ios::app | std::ios::binary);
        out << second.substr(0, second.size() / 2); // a write cut by a kill
    }
    const ResultsFile cut = readResults(path);
    CHECK(cut.records.size() == 1);
    CHECK(cut.truncatedTail);
    CHECK(cut.completeBytes == full.size());

    CHECK(repairResults(path));
    CHECK(readFile(path) == full);
    appendLineDurably(path, second);
    const ResultsFile repaired = readResults(path);
    CHECK_FALSE(repaired.truncatedTail);
    REQUIRE(repaired.records.size() == 2);
    CHECK(repaired.records[1].run == 4);

    // A damaged line in the middle is not a kill: it is an error naming the line.
    writeFileAtomically(path, full + "not json\n" + second + "\n");
    CHECK_THROWS_WITH(readResults(path), Catch::Contains("results.jsonl:2"));
}

TEST_CASE("the study manifest round-trips", "[studies][results]")
{
    ScratchDir dir("manifest");
    StudyManifest m;
    m.name = "paper";
    m.description = "the protocol";
    m.source = "examples/paper/study.yaml";
    m.problems = {"lattice:scenario=paper-1", "lattice:scenario=paper-2"};
    m.optimizers = {{"RADES", "rades", "rades:F=0.7"}, {"DERAND", "derand", "derand:F=0.7"}};
    m.runs = 20;
    m.budget = 300;
    m.seed = 7;
    writeFileAtomically(dir.file("study.json"), toJson(m));
    const StudyManifest back = readManifest(dir.file("study.json"));
    CHECK(back.name == m.name);
    CHECK(back.problems == m.problems);
    REQUIRE(back.optimizers.size() == 2);
    CHECK(back.optimizers[1].label == "DERAND");
    CHECK(back.optimizers[1].canonical == "derand:F=0.7");
    CHECK(back.runs == 20);
    CHECK(back.budget == 300);
    CHECK(back.seed == 7);
    CHECK_THROWS_WITH(readManifest(dir.file("none.json")), Catch::Contains("none.json"));
}
