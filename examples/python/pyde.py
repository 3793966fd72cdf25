"""A differential evolution written in Python: DE/rand/1/bin with a dithered scale factor (F drawn
per generation from [F_min, F_max]). Registered with junction.register_optimizer, it runs wherever a
built-in optimizer runs (solve, studies, the conformance suite). Every random draw comes from the
run's junction.Rng, so the same seed gives the same run."""

import junction


class DitheredDE:
    parameters = {
        "NP": (20, 4, 10000, "population size"),
        "F_min": (0.4, 0.0, 2.0, "smallest scale factor of the dither"),
        "F_max": (0.9, 0.0, 2.0, "largest scale factor of the dither"),
        "CR": (0.9, 0.0, 1.0, "crossover rate"),
    }

    def __init__(self, params):
        self.np = params["NP"]
        self.f_min, self.f_max = params["F_min"], params["F_max"]
        self.cr = params["CR"]

    def search(self, problem, rng):
        lo, hi, n = problem.lower, problem.upper, problem.dimension
        pop = [[rng.uniform(lo[d], hi[d]) for d in range(n)] for _ in range(self.np)]
        cost = [problem.evaluate(x) for x in pop]  # BudgetExhausted ends the search
        while True:
            f = rng.uniform(self.f_min, self.f_max)
            for i in range(self.np):
                a, b, c = self._three_others(rng, i)
                j_rand = rng.index(n)
                trial = list(pop[i])
                for d in range(n):
                    if d == j_rand or rng.uniform() < self.cr:
                        v = pop[a][d] + f * (pop[b][d] - pop[c][d])
                        # Out of the box: halfway between the parent and the violated bound.
                        if v < lo[d]:
                            v = 0.5 * (pop[i][d] + lo[d])
                        elif v > hi[d]:
                            v = 0.5 * (pop[i][d] + hi[d])
                        trial[d] = v
                t = problem.evaluate(trial)
                if t <= cost[i]:
                    pop[i], cost[i] = trial, t

    def _three_others(self, rng, i):
        picked = []
        while len(picked) < 3:
            r = rng.index(self.np)
            if r != i and r not in picked:
                picked.append(r)
        return picked


def register(name="py.de"):
    if name not in junction.list_optimizers():
        junction.register_optimizer(name, DitheredDE, "DE/rand/1/bin with dithered F, written in Python")
    return name
