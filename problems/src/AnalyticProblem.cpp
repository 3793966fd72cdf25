#include "junction/problems/AnalyticProblem.h"

#include "junction/framework/Rng.h"

#include <cmath>
#include <numbers>

namespace junction::problems
{
    ParamSet AnalyticProblem::parameters()
    {
        ParamSet p;
        p.declareInteger("dim", 10, 1, 10000, "number of variables");
        p.declareReal("bound", 5.0, 1e-6, 1e6, "the box is [-bound, bound]^dim");
        p.declareBoolean("shift", false, "move the optimum to a random point inside 80% of the box");
        p.declareBoolean("rotate", false, "apply a random orthogonal rotation (makes the function non-separable)");
        p.declareInteger("instance", 1, 0, 1000000, "seed of the shift and rotation");
        return p;
    }

    AnalyticProblem::AnalyticProblem(Function function, const ParamSet &params)
      : function_(function)
      , rotated_(params.boolean("rotate"))
    {
        const auto dim = static_cast<Eigen::Index>(params.integer("dim"));
        const double bound = params.real("bound");
        name_ = params.owner() + ":" + params.toString();
        bounds_.lower.assign(dim, -bound);
        bounds_.upper.assign(dim, bound);
        canonical_ = Eigen::VectorXd::Constant(dim, function_ == Function::Rosenbrock ? 1.0 : 0.0);
        optimum_ = canonical_;
        Rng rng(deriveSeed(static_cast<std::uint64_t>(params.integer("instance")), {hashName("analytic")}));
        if (params.boolean("shift"))
            for (Eigen::Index i = 0; i < dim; ++i)
                optimum_[i] = rng.uniform(-0.8 * bound, 0.8 * bound);
        rotation_ = Eigen::MatrixXd::Identity(dim, dim);
        if (rotated_)
        {
            Eigen::MatrixXd g(dim, dim);
            for (Eigen::Index i = 0; i < dim; ++i)
                for (Eigen::Index j = 0; j < dim; ++j)
                    g(i, j) = rng.normal();
            Eigen::HouseholderQR<Eigen::MatrixXd> qr(g);
            rotation_ = qr.householderQ();
        }
    }

    double AnalyticProblem::raw(const Eigen::VectorXd &z) const
    {
        const Eigen::Index n = z.size();
        switch (function_)
        {
        case Function::Sphere:
            return z.squaredNorm();
        case Function::Ellipsoid:
        {
            double s = 0.0;
            for (Eigen::Index i = 0; i < n; ++i)
                s += std::pow(1e6, n > 1 ? double(i) / double(n - 1) : 0.0) * z[i] * z[i];
            return s;
        }
        case Function::Rosenbrock:
        {
            double s = 0.0;
            for (Eigen::Index i = 0; i + 1 < n; ++i)
                s += 100.0 * std::pow(z[i + 1] - z[i] * z[i], 2) + std::pow(1.0 - z[i], 2);
            return s;
        }
        case Function::Rastrigin:
            return 10.0 * double(n) + (z.array().square() - 10.0 * (2.0 * std::numbers::pi * z.array()).cos()).sum();
        case Function::Ackley:
            return -20.0 * std::exp(-0.2 * std::sqrt(z.squaredNorm() / double(n))) -
                   std::exp((2.0 * std::numbers::pi * z.array()).cos().sum() / double(n)) + 20.0 + std::numbers::e;
        case Function::Griewank:
        {
            double prod = 1.0;
            for (Eigen::Index i = 0; i < n; ++i)
                prod *= std::cos(z[i] / std::sqrt(double(i + 1)));
            return 1.0 + z.squaredNorm() / 4000.0 - prod;
        }
        }
        return 0.0;
    }

    Evaluation AnalyticProblem::evaluate(std::span<const double> x) const
    {
        const Eigen::Map<const Eigen::VectorXd> xv(x.data(), static_cast<Eigen::Index>(x.size()));
        Eigen::VectorXd z = xv - optimum_;
        if (rotated_)
            z = rotation_ * z;
        z += canonical_;
        Evaluation e;
        e.cost = std::max(0.0, raw(z)); // rounding can leave Ackley a hair below zero at the optimum
        return e;
    }
} // namespace junction::problems
