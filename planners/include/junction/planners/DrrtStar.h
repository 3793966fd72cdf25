#pragma once
// dRRT*: Shome, Solovey, Dobson, Halperin, Bekris, "dRRT*: Scalable and informed asymptotically-
// optimal multi-robot motion planning", Autonomous Robots 44, 2020; with the waiting option of
// fast-dRRT (Mangette, Tokekar, ICRA 2020). Searches the tensor product of the robots' lattice
// roadmaps implicitly; details and interpretations in docs/planning.md.

#include "junction/framework/Params.h"
#include "junction/framework/Rng.h"
#include "junction/planners/PlannerFailure.h"
#include "junction/planners/SeededPlanner.h"
#include "junction/planners/lattice/CompositeConflicts.h"
#include "junction/planners/lattice/CompositeNearest.h"
#include "junction/planners/lattice/CompositeRoadmap.h"
#include "junction/planners/lattice/LatticeRoadmap.h"
#include "junction/planners/scenario/Retiming.h"
#include "junction/planners/scenario/Trajectory.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <ompl/base/Planner.h>
#include <string>
#include <unordered_map>
#include <vector>

namespace junction::planners
{
    /** A vertex of the tensor product: one lattice vertex per robot. */
    using CompositeVertex = std::vector<std::uint32_t>;

    /** How far the search got, for grading failures. */
    struct DrrtProgress
    {
        std::size_t robotsAtGoal = 0;      // in the tree node that is closest to the goal
        double remainingArc = 0.0;         // sum over robots of the reference arc length still to go
        double remainingCostToGo = 0.0;    // sum over robots of the lattice cost-to-go (H)
        std::vector<std::uint32_t> vertex; // that node's lattice vertex of each robot
    };

    /** What seeding with prioritized planning gave (DrrtStar::setSeedPlanner("pp")). */
    struct DrrtSeedOutcome
    {
        bool ran = false;       // the seed planner was run
        bool solved = false;    // it returned a plan on the lattices
        bool converted = false; // that plan became a composite path in the tree
        double cost = 0.0;      // the objective's value of the plan as the seed planner timed it
        double seconds = 0.0;
        std::string failure; // why it did not solve or convert; empty when both succeeded
    };

    class DrrtStar : public ompl::base::Planner, public planners::SeededPlanner, public planners::PlannerFailure
    {
    public:
        /** dRRT*'s knobs, the one declaration of their defaults, ranges and help: the planner's OMPL
            parameters and its initial values are made from it, the lattice problem offers it.
            iterations (default 2000), goal_bias (0.2), fast_waiting (true), max_step (defaultMaxStep),
            objective (length), w (0, the weight of `weighted`) and seed (none: the paper's search;
            pp: prioritized planning on the same lattices gives the first incumbent). */
        static ParamSet parameters();

        /** `si` is the composite space: a CompoundStateSpace whose component i is an SE2 space (or
            derived) for robot i; one lattice per robot. */
        DrrtStar(const ompl::base::SpaceInformationPtr &si, Lattices roadmaps, std::vector<RobotSpec> robots);
        ~DrrtStar() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** Iteration budget: each iteration is one expansion attempt. Deterministic, unlike time. */
        void setIterations(unsigned int iterations)
        {
            iterations_ = iterations;
        }
        unsigned int getIterations() const
        {
            return iterations_;
        }
        /** Probability of a greedy expansion towards the goal from the tree node nearest to it. */
        void setGoalBias(double bias);
        double getGoalBias() const
        {
            return goalBias_;
        }
        /** fast-dRRT: robots in conflict wait at their vertex instead of the expansion being dropped. */
        void setFastWaiting(bool fast)
        {
            fastWaiting_ = fast;
        }
        bool getFastWaiting() const
        {
            return fastWaiting_;
        }
        /** Resolution of the conservative robot-robot test: no footprint point moves more than this
            between two samples, and each footprint grows by at most half of it. Any positive value:
            a benchmark hands dRRT* its problem's resolution, which may lie outside max_step's range. */
        void setMaxStep(double maxStep);
        double getMaxStep() const
        {
            return maxStep_;
        }
        /** What the tree's costs measure (Objective.h): length (default), makespan, flowtime, delay
            or weighted; throws PlanningError naming the allowed names. */
        void setObjective(const std::string &name);
        std::string getObjective() const
        {
            return objective_.name();
        }
        /** w of the weighted objective, >= 0. */
        void setWeight(double w);
        double getWeight() const
        {
            return objective_.weight;
        }
        const Objective &objective() const
        {
            return objective_;
        }
        /** The incumbent a solve starts from: "none" (the paper's search), "pp" (prioritized
            planning on the same lattices, docs/planning.md "Seeding with prioritized planning") or
            "auto" (the default: pp for the time objectives, none for length); throws PlanningError
            naming the allowed names. */
        void setSeedPlanner(const std::string &name);
        std::string getSeedPlanner() const
        {
            return seedPlanner_;
        }
        /** Whether solve() seeds with prioritized planning: seed pp, or auto with a time objective. */
        bool seedsWithPrioritized() const;
        /** Seed of the planner's own random stream (OMPL's global generator is not used). */
        void setSeed(std::uint64_t seed) override
        {
            seed_ = seed;
        }
        std::uint64_t getSeed() const
        {
            return seed_;
        }

        /** After solve: the composite vertices of the best solution, start to goal (with seed=pp,
            when the seed's own plan is the best, its composite path); empty if none. */
        const std::vector<CompositeVertex> &solutionVertices() const
        {
            return solution_;
        }
        /** Cost of the best solution under the objective (time objectives: synchronized steps,
            before retiming); +inf if none. */
        double bestCost() const
        {
            return bestCost_.load();
        }
        /** After solve: the best solution as it is executed when that is not the synchronized
            steps of solutionVertices(): retimed for the time objectives, the seed planner's own
            trajectories when they are the best; empty otherwise (length without a seed). */
        const std::vector<RobotTrajectory> &executedTrajectories() const
        {
            return executed_;
        }
        /** The objective's value of that execution (+inf if none): what the candidates are ranked by. */
        double executedCost() const
        {
            return executedCost_;
        }
        /** True when the best solution is the seed planner's own plan. */
        bool bestIsSeedPlan() const
        {
            return bestIsSeedPlan_;
        }
        const DrrtSeedOutcome &seedOutcome() const
        {
            return seedOutcome_;
        }
        /** H of the start under the objective: no solution is cheaper. */
        double lowerBound() const
        {
            return lowerBound_;
        }
        unsigned int iterationsDone() const
        {
            return iterationsDone_.load();
        }
        /** Memory bound of the search tree: at maxNodes(robots) nodes (about maxTreeBytes) the
            search ends as its iteration budget would, with what it found; failure() says so. */
        static constexpr std::size_t maxTreeBytes = std::size_t(1) << 30;
        /** Bytes of one node: per robot its vertex, position and index entries and the OMPL state
            that getPlannerData() makes of it for benchmarks; fixed: parent, costs, children, hash
            entry. Calibrated on grid-3x3-100 (docs/reliability.md): about 19 KB a node there. */
        static constexpr std::size_t nodeBytesPerRobot = 96;
        static constexpr std::size_t nodeBytesFixed = 100;
        static std::size_t maxNodes(std::size_t robots);
        /** A smaller node bound than maxNodes(robots) (0: that one). */
        void setNodeBound(std::size_t nodes)
        {
            nodeBound_ = nodes;
        }
        /** Whether solve() hands its solution to the problem definition as an OMPL path (default:
            yes, OMPL's contract). A caller that reads solutionVertices() and executedTrajectories()
            instead, as the lattice pipeline does, may turn it off: a retimed plan's path has a
            compound state at every event time of any robot, and making and freeing them costs a
            delay evaluation about 5 % (docs/performance.md). The status is the same. */
        void setRecordsPath(bool records)
        {
            recordsPath_ = records;
        }
        bool getRecordsPath() const
        {
            return recordsPath_;
        }
        /** Iteration at which the first solution was found (0: none) and its cost. */
        unsigned int firstSolutionIteration() const
        {
            return firstSolutionIteration_;
        }
        double firstSolutionCost() const
        {
            return firstSolutionCost_;
        }
        std::size_t treeSize() const
        {
            return parent_.size();
        }
        const DrrtProgress &progress() const
        {
            return progress_;
        }
        const CompositeConflicts::Stats &conflictStats() const;

    private:
        using RobotGraph = CompositeRoadmap::RobotGraph;
        using OutMotion = CompositeRoadmap::OutMotion;

        const RobotGraph &graph(std::size_t i) const
        {
            return roadmap_->graph(i);
        }
        void resetTree();
        /** fast-dRRT: while two robots' motions conflict, the one of lower priority (or the moving
            one against a standing one) waits, or with `sidestep` first tries its next-best edges
            towards the goal; false when nothing is left moving. */
        bool resolveConflicts(const std::uint32_t *from, std::vector<std::uint32_t> &to, bool sidestep);
        /** A random robot priority consistent with the goal dependencies. */
        void drawPriority();
        void computeGoalDependencies();
        /** Choose-parent, insertion (or re-parenting of an existing node) and rewiring for the
            free step source -> to; the node, or -1 when the tree did not change. */
        int connect(std::size_t source, const std::vector<std::uint32_t> &to);
        template <class Visit> void forNeighbours(const std::uint32_t *v, bool predecessors, Visit visit) const;

        /** Robot i's next vertex from u along its lattice's shortest path (u itself at the goal). */
        std::uint32_t greedyTarget(std::size_t i, std::uint32_t u) const;
        void greedyTargets(const std::uint32_t *from, std::vector<std::uint32_t> &to) const;
        void oracleTargets(const std::uint32_t *from, const std::vector<Vec2> &sample,
                           std::vector<std::uint32_t> &to) const;
        std::size_t nearest(const std::vector<Vec2> &sample) const;
        double heuristic(const std::uint32_t *v) const;

        const std::uint32_t *node(std::size_t n) const
        {
            return &vertices_[n * robotCount_];
        }
        int findNode(const std::uint32_t *v) const;
        std::size_t addNode(const std::uint32_t *v, int parent, double cost);
        void reparent(std::size_t n, std::size_t parent, double cost);
        void updateProgress(std::size_t n);
        void extractSolution();
        std::vector<CompositeVertex> pathTo(int n) const;
        CompositePoses posesOf(const std::vector<CompositeVertex> &path) const;
        /** Runs prioritized planning on the lattices, takes its plan as the incumbent and its
            composite path into the tree (seed=pp). */
        void seedWithPrioritized(const ompl::base::PlannerTerminationCondition &ptc);
        /** Time objectives: ranks the tree's current goal path by its retimed execution and keeps
            it when it beats the incumbent. */
        void offerCandidate(std::vector<CompositeVertex> path);

        Lattices roadmaps_;
        std::vector<RobotSpec> robots_;
        std::size_t robotCount_;
        std::unique_ptr<CompositeRoadmap> roadmap_; // made by setup()

        unsigned int iterations_ = 0; // the knobs, set from parameters()
        double goalBias_ = 0.0;
        bool fastWaiting_ = false;
        double maxStep_ = 0.0;
        Objective objective_;
        std::uint64_t seed_ = 1;
        std::size_t nodeBound_ = 0;
        std::string seedPlanner_ = "auto";
        bool recordsPath_ = true;

        // The tree: node n's composite vertex is vertices_[n * N, (n + 1) * N).
        std::vector<std::uint32_t> vertices_;
        CompositeNearest positions_;    // the vertices' positions, for nearest()
        std::vector<Vec2> position_;    // scratch: one node's positions
        std::size_t nearestToGoal_ = 0; // node nearest to the composite goal, kept as nodes are added
        double nearestToGoalDistance_ = 0.0;
        std::vector<int> parent_;
        std::vector<double> cost_;
        std::vector<double> heuristic_;
        std::vector<std::vector<std::uint32_t>> children_;
        std::unordered_multimap<std::uint64_t, std::uint32_t> index_;
        std::vector<std::vector<std::vector<std::uint32_t>>> byVertex_; // [robot][vertex] -> nodes
        std::vector<std::uint32_t> priority_;                           // robot ranks of the current expansion
        std::vector<std::vector<std::uint32_t>> mustPrecede_;           // [j]: robots that must pass j's goal first
        std::vector<std::uint32_t> blockedBy_;                          // [i]: the j whose mustPrecede_ holds i
        std::vector<std::uint32_t> blocking_, ready_, unranked_;        // scratch of drawPriority
        std::vector<char> ranked_;                                      // scratch of drawPriority
        std::vector<std::uint32_t> motions_;                            // scratch
        std::vector<std::pair<double, std::uint32_t>> candidates_;      // scratch
        std::vector<CompositeConflicts::RobotPair> pairs_;              // scratch of resolveConflicts
        unsigned int firstSolutionIteration_ = 0;
        double firstSolutionCost_ = 0.0;
        int goalNode_ = -1;

        std::vector<CompositeVertex> solution_;
        std::vector<RobotTrajectory> executed_;
        double executedCost_ = 0.0;
        double freeFlow_ = 0.0;          // sum_i free-flow time, the baseline of delay
        double candidateTreeCost_ = 0.0; // tree cost of the last goal path offered
        bool lastCandidateLost_ = true;  // the last retimed candidate (if any) did not beat the incumbent
        RetimingMemo retimingMemo_;      // sweep tests shared by the candidates of one solve
        bool bestIsSeedPlan_ = false;
        DrrtSeedOutcome seedOutcome_;
        std::atomic<double> bestCost_;
        std::atomic<unsigned int> iterationsDone_{0};
        double lowerBound_ = 0.0;
        DrrtProgress progress_;
        Rng *rng_ = nullptr;                                  // the stream of the running solve()
        mutable std::vector<ompl::base::State *> dataStates_; // owned states handed to PlannerData
    };
} // namespace junction::planners
