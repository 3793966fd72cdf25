#include "junction/optimizers/Builtins.h"

#include "junction/optimizers/NloptOptimizer.h"
#include "junction/optimizers/RandomSearch.h"
#include "junction/optimizers/de/BetaCode.h"
#include "junction/optimizers/de/Dcmaea.h"
#include "junction/optimizers/de/DeRand.h"
#include "junction/optimizers/de/DeSim.h"
#include "junction/optimizers/de/Desps.h"
#include "junction/optimizers/de/Obde.h"
#include "junction/optimizers/de/Rades.h"
#include "junction/optimizers/de/Rbde.h"
#include "junction/optimizers/de/UmsShade.h"

namespace junction
{
    void registerBuiltinOptimizers(Registry<Optimizer> &registry)
    {
        using namespace optimizers;
        registry.add<RandomSearch>("random-search", "uniform random sampling in the box (baseline)");
        registry.add<Rades>("rades", "the paper's rank-based DE with a successful archive (RADES)");
        registry.add<DeRand>("derand", "DE/rand/1/bin, Storn and Price's classic differential evolution");
        registry.add<Rbde>("rbde", "rank-based DE: all donors drawn by linear ranking (Sutton et al. 2007)");
        registry.add<Desps>("desps", "DE/rand/1/bin with successful-parent selection on stagnation (Guo et al. 2015)");
        registry.add<Obde>("obde", "opposition-based DE with opposite initialisation and jumps (Rahnamayan et al.)");
        registry.add<BetaCode>("betacode", "DE with stochastic beta-distributed opposites (Park and Lee 2016)");
        registry.add<DeSim>("desim", "DE whose donors move from dissimilar to similar members over the budget");
        registry.add<Dcmaea>("dcmaea", "DE blended with a CMA-ES sample, DE share growing (Ghosh et al. 2012)");
        registry.add<UmsShade>("ums-shade", "SHADE evaluating the best of three trials by a Lipschitz underestimate");
        registerNloptOptimizers(registry);
    }
} // namespace junction
