#include "junction/optimizers/NloptOptimizer.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <nlopt.h>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace junction::optimizers
{
    namespace
    {
        using Algorithm = NloptOptimizer::Algorithm;

        struct AlgorithmInfo
        {
            Algorithm algorithm;
            const char *name; // registry name without the "nlopt." prefix
            nlopt_algorithm code;
            const char *description;
            bool local;       // converges to one local optimum; has tolerances
            bool usesStart;   // NLopt reads the initial point x0
            bool drawsRandom; // draws from NLopt's random generator
            bool hasPopulation;
            std::size_t minDimension;
        };

        // drawsRandom was checked by running each algorithm twice from the same x0 with different
        // nlopt_srand seeds (NLopt 2.7.1): only these traces differ. MLSL-LDS itself is deterministic
        // (Sobol points) but inherits its local optimizer's randomness.
        const AlgorithmInfo algorithms[] = {
            {Algorithm::DirectL, "direct-l", NLOPT_GN_DIRECT_L,
             "DIRECT-L, locally biased dividing rectangles (Gablonsky & Kelley 2001); deterministic", false, false,
             false, false, 1},
            {Algorithm::DirectLRand, "direct-l-rand", NLOPT_GN_DIRECT_L_RAND,
             "DIRECT-L with random tie-breaking among the longest sides (Gablonsky & Kelley 2001)", false, false, true,
             false, 1},
            {Algorithm::Crs2Lm, "crs2-lm", NLOPT_GN_CRS2_LM,
             "controlled random search with local mutation (Kaelo & Ali 2006)", false, true, true, true, 1},
            {Algorithm::Isres, "isres", NLOPT_GN_ISRES,
             "improved stochastic ranking evolution strategy (Runarsson & Yao 2005)", false, true, true, true, 1},
            {Algorithm::Esch, "esch", NLOPT_GN_ESCH,
             "evolution strategy with Cauchy mutation (da Silva Santos et al. 2010)", false, true, true, true, 1},
            {Algorithm::MlslLds, "mlsl-lds", NLOPT_G_MLSL_LDS,
             "multi-level single-linkage multistart on Sobol points (Kan & Timmer 1987) with a local optimizer", false,
             true, false, true, 1},
            {Algorithm::Cobyla, "cobyla", NLOPT_LN_COBYLA,
             "COBYLA, linear approximations on a simplex (Powell 1994); local", true, true, false, false, 1},
            {Algorithm::Bobyqa, "bobyqa", NLOPT_LN_BOBYQA,
             "BOBYQA, bound-constrained quadratic models (Powell 2009); local", true, true, false, false, 1},
            {Algorithm::NewuoaBound, "newuoa-bound", NLOPT_LN_NEWUOA_BOUND,
             "NEWUOA quadratic models, bounds by MMA subproblems (Powell 2004); local, needs n >= 2", true, true, false,
             false, 2},
            {Algorithm::Praxis, "praxis", NLOPT_LN_PRAXIS, "PRAXIS principal-axis method (Brent 1972); local", true,
             true, true, false, 1},
            {Algorithm::NelderMead, "neldermead", NLOPT_LN_NELDERMEAD,
             "Nelder-Mead simplex (Nelder & Mead 1965), bounds by projection; local", true, true, false, false, 1},
            {Algorithm::Sbplx, "sbplx", NLOPT_LN_SBPLX,
             "Sbplx, Nelder-Mead on subspaces after Rowan's Subplex (1990); local", true, true, false, false, 1},
        };

        const AlgorithmInfo &info(Algorithm algorithm)
        {
            for (const auto &a : algorithms)
                if (a.algorithm == algorithm)
                    return a;
            throw std::logic_error("NloptOptimizer: algorithm without a table entry");
        }

        const AlgorithmInfo &localInfo(const std::string &name)
        {
            for (const auto &a : algorithms)
                if (a.local && a.name == name)
                    return a;
            throw std::logic_error("NloptOptimizer: unknown local optimizer '" + name + "'");
        }

        std::vector<std::string> localNames()
        {
            std::vector<std::string> names;
            for (const auto &a : algorithms)
                if (a.local)
                    names.emplace_back(a.name);
            return names;
        }

        /** Serializes runs of algorithms that use NLopt's random generator, which is global state. */
        std::mutex &nloptRngMutex()
        {
            static std::mutex mutex;
            return mutex;
        }

        /** nlopt_optimize reseeds from the clock when nlopt_srand was never called; seeding once up
            front keeps a deterministic run from overwriting the generator of a locked stochastic run. */
        void seedNloptOnce()
        {
            static std::once_flag once;
            std::call_once(once,
                           []
                           {
                               const std::lock_guard<std::mutex> guard(nloptRngMutex());
                               nlopt_srand(0);
                           });
        }

        struct OptDeleter
        {
            void operator()(nlopt_opt opt) const
            {
                nlopt_destroy(opt);
            }
        };
        using OptHandle = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

        OptHandle createOpt(nlopt_algorithm code, std::size_t n)
        {
            OptHandle opt(nlopt_create(code, static_cast<unsigned>(n)));
            if (!opt)
                throw std::bad_alloc();
            return opt;
        }

        /** What NLopt sees for a non-finite cost before any finite one: above any real cost, yet
            small enough that NLopt's quadratic models can square it without overflow. */
        constexpr double unseenPenalty = 1e30;

        /** State shared with the C callback. */
        struct Callback
        {
            ObservedProblem &problem;
            nlopt_opt opt;
            double &worstFinite; // over the whole search, restarts included; NaN until one is seen
            std::vector<double> point;
            std::exception_ptr error;
        };

        /** The finite stand-in NLopt sees for a non-finite cost and for refused evaluations. */
        double plateau(const Callback &c)
        {
            return std::isnan(c.worstFinite) ? unseenPenalty : c.worstFinite;
        }

        // Called from NLopt's C code: must not throw. After a forced stop NLopt may still call it a
        // few times (and NEWUOA-BOUND solves one more subproblem), hence a finite value there too.
        double objective(unsigned n, const double *x, double * /*grad*/, void *data) noexcept
        {
            auto &c = *static_cast<Callback *>(data);
            if (c.error || c.problem.exhausted())
            {
                nlopt_force_stop(c.opt);
                return plateau(c);
            }
            try
            {
                const Bounds &b = c.problem.bounds();
                for (unsigned j = 0; j < n; ++j)
                    c.point[j] = std::isnan(x[j]) ? b.lower[j] : std::clamp(x[j], b.lower[j], b.upper[j]);
                const double cost = c.problem.evaluate(c.point);
                if (std::isfinite(cost))
                {
                    if (!(cost <= c.worstFinite))
                        c.worstFinite = cost;
                    return cost;
                }
                // The observer records +inf; NLopt sees a plateau at the worst finite cost instead, because
                // +inf hangs NEWUOA-BOUND's subproblem and keeps simplex methods from ever converging.
                return plateau(c);
            }
            catch (...)
            {
                c.error = std::current_exception();
                nlopt_force_stop(c.opt);
                return plateau(c);
            }
        }

        void check(nlopt_result result, nlopt_opt opt, const std::string &owner, const char *what)
        {
            if (result < 0)
            {
                const char *message = nlopt_get_errmsg(opt);
                throw std::runtime_error(owner + ": NLopt refused " + what + (message ? ": " : "") +
                                         (message ? message : ""));
            }
        }

        std::vector<double> randomPoint(const Bounds &b, Rng &rng)
        {
            std::vector<double> x(b.dimension());
            for (std::size_t j = 0; j < x.size(); ++j)
                x[j] = rng.uniform(b.lower[j], b.upper[j]);
            return x;
        }
    } // namespace

    ParamSet NloptOptimizer::parameters(Algorithm algorithm)
    {
        const AlgorithmInfo &a = info(algorithm);
        ParamSet p(std::string("nlopt.") + a.name);
        if (a.usesStart)
            p.declareChoice("start", "random", {"random", "centre"},
                            "first start point: a uniform random point or the box centre");
        if (a.usesStart || a.drawsRandom)
            p.declareBoolean("restarts", true,
                             "when NLopt stops before the budget, restart from a uniform random point with a "
                             "fresh seed, so the whole budget is used");
        if (algorithm == Algorithm::MlslLds)
            p.declareChoice("local", "bobyqa", localNames(), "local optimizer started from promising points");
        if (a.local || algorithm == Algorithm::MlslLds)
        {
            // NLopt's own defaults for MLSL's local searches.
            p.declareReal("xtol_rel", 1e-7, 0.0, 1.0,
                          "a local search has converged when a step changes x by less than xtol_rel * |x|");
            p.declareReal("ftol_rel", 1e-15, 0.0, 1.0,
                          "a local search has converged when a step changes f by less than ftol_rel * |f|");
        }
        if (a.hasPopulation)
            p.declareInteger("population", 0, 0, 1000000,
                             algorithm == Algorithm::MlslLds ? "sample points per MLSL iteration; 0 = NLopt's 4"
                                                             : "population size; 0 = NLopt's default");
        return p;
    }

    NloptOptimizer::NloptOptimizer(Algorithm algorithm, const ParamSet &params)
      : Optimizer(params)
      , algorithm_(algorithm)
    {
    }

    bool NloptOptimizer::drawsFromNloptRng() const
    {
        if (info(algorithm_).drawsRandom)
            return true;
        return algorithm_ == Algorithm::MlslLds && localInfo(params().choice("local")).drawsRandom;
    }

    bool NloptOptimizer::isStochastic() const
    {
        if (drawsFromNloptRng())
            return true;
        return info(algorithm_).usesStart && (params().choice("start") == "random" || params().boolean("restarts"));
    }

    void NloptOptimizer::checkDimension(std::size_t n) const
    {
        auto reject = [&](const std::string &why) {
            throw std::invalid_argument(name() + ": cannot run on a problem with " + std::to_string(n) +
                                        " variables: " + why);
        };
        const AlgorithmInfo &a = info(algorithm_);
        if (n < a.minDimension)
            reject("it needs at least " + std::to_string(a.minDimension));
        if (n > UINT_MAX)
            reject("NLopt takes at most " + std::to_string(UINT_MAX));
        if (algorithm_ == Algorithm::MlslLds)
        {
            const AlgorithmInfo &local = localInfo(params().choice("local"));
            if (n < local.minDimension)
                reject("its local optimizer " + std::string(local.name) + " needs at least " +
                       std::to_string(local.minDimension));
            if (n > 1111)
                reject("NLopt's Sobol sequence has at most 1111 dimensions");
        }
        if (algorithm_ == Algorithm::Crs2Lm)
        {
            const auto population = static_cast<std::size_t>(params().integer("population"));
            if (population != 0 && population < n + 1)
                reject("population=" + std::to_string(population) + " is below n + 1 = " + std::to_string(n + 1));
        }
    }

    void NloptOptimizer::search(ObservedProblem &problem, Rng &rng) const
    {
        const std::size_t n = problem.dimension();
        checkDimension(n);
        const AlgorithmInfo &a = info(algorithm_);
        const Bounds &b = problem.bounds();

        seedNloptOnce();
        std::unique_lock<std::mutex> lock(nloptRngMutex(), std::defer_lock);
        const bool seeded = drawsFromNloptRng();
        if (seeded)
            lock.lock();

        // NLopt rejects an x0 outside the bounds even for algorithms that ignore it (DIRECT).
        std::vector<double> x0(n);
        for (std::size_t j = 0; j < n; ++j)
            x0[j] = 0.5 * (b.lower[j] + b.upper[j]);
        if (a.usesStart && params().choice("start") == "random")
            x0 = randomPoint(b, rng);
        const bool restarts = params().contains("restarts") && params().boolean("restarts");
        double worstFinite = std::numeric_limits<double>::quiet_NaN();
        for (bool first = true; !problem.exhausted(); first = false)
        {
            if (!first)
            {
                if (!restarts)
                    break;
                if (a.usesStart)
                    x0 = randomPoint(b, rng);
            }
            if (seeded)
                nlopt_srand(static_cast<unsigned long>(rng.nextSeed()));
            const std::size_t before = problem.evaluations();
            runOnce(problem, x0, worstFinite);
            if (problem.evaluations() == before)
                break; // NLopt stopped without evaluating: a restart would do the same
        }
    }

    void NloptOptimizer::runOnce(ObservedProblem &problem, std::vector<double> x0, double &worstFinite) const
    {
        const std::size_t n = problem.dimension();
        const AlgorithmInfo &a = info(algorithm_);
        const Bounds &b = problem.bounds();
        OptHandle opt = createOpt(a.code, n);
        Callback callback{problem, opt.get(), worstFinite, std::vector<double>(n), nullptr};
        const std::string &owner = name();

        check(nlopt_set_lower_bounds(opt.get(), b.lower.data()), opt.get(), owner, "the lower bounds");
        check(nlopt_set_upper_bounds(opt.get(), b.upper.data()), opt.get(), owner, "the upper bounds");
        check(nlopt_set_min_objective(opt.get(), objective, &callback), opt.get(), owner, "the objective");
        const int maxeval = static_cast<int>(std::min<std::size_t>(problem.remaining(), INT_MAX));
        check(nlopt_set_maxeval(opt.get(), maxeval), opt.get(), owner, "maxeval");
        if (a.hasPopulation && params().integer("population") > 0)
            check(nlopt_set_population(opt.get(), static_cast<unsigned>(params().integer("population"))), opt.get(),
                  owner, "the population");
        if (a.local)
        {
            check(nlopt_set_xtol_rel(opt.get(), params().real("xtol_rel")), opt.get(), owner, "xtol_rel");
            check(nlopt_set_ftol_rel(opt.get(), params().real("ftol_rel")), opt.get(), owner, "ftol_rel");
        }
        if (algorithm_ == Algorithm::MlslLds)
        {
            // MLSL copies the local optimizer; the legacy GN_MLSL* constants crash without one.
            OptHandle local = createOpt(localInfo(params().choice("local")).code, n);
            check(nlopt_set_xtol_rel(local.get(), params().real("xtol_rel")), local.get(), owner, "xtol_rel");
            check(nlopt_set_ftol_rel(local.get(), params().real("ftol_rel")), local.get(), owner, "ftol_rel");
            check(nlopt_set_local_optimizer(opt.get(), local.get()), opt.get(), owner, "the local optimizer");
        }

        double best = HUGE_VAL;
        const nlopt_result result = nlopt_optimize(opt.get(), x0.data(), &best);
        if (callback.error)
            std::rethrow_exception(callback.error);
        // Negative results other than these are ours (forced stop) or benign ends of a run: roundoff
        // limits and NLOPT_FAILURE, which some methods return after +inf costs.
        if (result == NLOPT_INVALID_ARGS || result == NLOPT_OUT_OF_MEMORY)
            check(result, opt.get(), owner, "the run");
    }

    void registerNloptOptimizers(Registry<Optimizer> &registry)
    {
        for (const auto &a : algorithms)
        {
            const Algorithm algorithm = a.algorithm;
            registry.add(
                std::string("nlopt.") + a.name, a.description,
                [algorithm] { return NloptOptimizer::parameters(algorithm); },
                [algorithm](const ParamSet &params) { return std::make_unique<NloptOptimizer>(algorithm, params); });
        }
    }
} // namespace junction::optimizers
