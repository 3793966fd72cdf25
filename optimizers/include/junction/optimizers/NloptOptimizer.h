#pragma once

#include "junction/framework/Optimizer.h"
#include "junction/framework/Registry.h"

#include <cstddef>
#include <vector>

namespace junction::optimizers
{
    /** NLopt's derivative-free algorithms (S. G. Johnson, "The NLopt nonlinear-optimization package",
        https://github.com/stevengj/nlopt, version 2.7.1) behind the Junction optimizer contract. One
        class serves every `nlopt.<name>` registry entry; the algorithm decides which parameters exist
        (a DIRECT run has no start point, only MLSL has a local optimizer). The papers of the single
        algorithms are named in their registry descriptions.

        Guarantees on top of NLopt:
        - The evaluation budget is exact. NLopt gets maxeval = the remaining budget, and the objective
          callback refuses (calls nlopt_force_stop, evaluates nothing) once the observer is exhausted,
          because some algorithms overshoot maxeval (CRS2 used 524 evaluations at maxeval=500).
        - Every evaluated point is inside the box: proposals are clamped component-wise (NaN goes to
          the lower bound) before evaluation. NLopt 2.7.1 keeps these algorithms inside the bounds, so
          this is a defensive repair that never fired in our tests.
        - Non-finite costs (the observer records them as +inf) reach NLopt as the worst finite cost
          seen so far in the search, or 1e30 before any (refused calls get the same value): on +inf
          NEWUOA-BOUND spins for minutes in its MMA subproblems, and Nelder-Mead and Sbplx never
          converge, so they never restart.
        - No exception crosses NLopt's C code: the callback catches, stores the exception, forces a
          stop, and the exception is rethrown after nlopt_optimize returns. (NLopt's own C++ wrapper
          also catches, but rethrows its own exception types and loses ours.)
        - Dimension limits are checked before any evaluation (NEWUOA-BOUND needs n >= 2, CRS2 a
          population of at least n + 1, Sobol points of MLSL-LDS exist up to n = 1111).
        - Seeds: algorithms that draw from NLopt's random generator are seeded with nlopt_srand from
          the run's Rng before every (re)start. That generator is process-wide state in NLopt (the
          Debian build makes it thread-local, other builds may not), so runs of these algorithms are
          serialized by a process-wide mutex; deterministic algorithms run concurrently.
        - NEWUOA-BOUND is slow: every trust-region step solves its subproblem with up to 1000 MMA
          iterations (NLopt's newuoa.c), about 3 ms per evaluation at n = 10 and 10 ms at n = 30 on
          our machine, against 0.2 ms at n = 30 for BOBYQA, which handles bounds natively.
        - Fixed budgets: with `restarts` on, a run that stops before the budget (a local method that
          converged, MLSL aborted by a local optimizer's roundoff error) restarts from a uniform random point with a
          fresh seed until the budget is spent. The best point over all restarts is the result. */
    class NloptOptimizer : public Optimizer
    {
    public:
        enum class Algorithm
        {
            DirectL,
            DirectLRand,
            Crs2Lm,
            Isres,
            Esch,
            MlslLds,
            Cobyla,
            Bobyqa,
            NewuoaBound,
            Praxis,
            NelderMead,
            Sbplx
        };

        static ParamSet parameters(Algorithm algorithm);
        NloptOptimizer(Algorithm algorithm, const ParamSet &params);

        bool isStochastic() const override;

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override;

    private:
        /** Throws std::invalid_argument when the algorithm cannot run on n variables. */
        void checkDimension(std::size_t n) const;
        bool drawsFromNloptRng() const;
        /** One NLopt run from x0 with maxeval = the remaining budget; worstFinite carries the worst
            finite cost seen across restarts. */
        void runOnce(ObservedProblem &problem, std::vector<double> x0, double &worstFinite) const;

        Algorithm algorithm_;
    };

    /** Adds nlopt.direct-l, nlopt.direct-l-rand, nlopt.crs2-lm, nlopt.isres, nlopt.esch, nlopt.mlsl-lds,
        nlopt.cobyla, nlopt.bobyqa, nlopt.newuoa-bound, nlopt.praxis, nlopt.neldermead and nlopt.sbplx. */
    void registerNloptOptimizers(Registry<Optimizer> &registry);
} // namespace junction::optimizers
