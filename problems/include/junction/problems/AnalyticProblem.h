#pragma once

#include "junction/framework/Params.h"
#include "junction/framework/Problem.h"

#include <Eigen/Dense>
#include <string>

namespace junction::problems
{
    /** The classic analytic test functions (as in COCO/BBOB and CEC suites), with an optional
        random shift of the optimum and random rotation: f(R (x - x*) + c), where c is the
        function's canonical optimum and x* = c unless shifted. Each function is registered under
        its own name. */
    class AnalyticProblem : public Problem
    {
    public:
        enum class Function
        {
            Sphere,
            Ellipsoid,
            Rosenbrock,
            Rastrigin,
            Ackley,
            Griewank
        };

        static ParamSet parameters();
        AnalyticProblem(Function function, const ParamSet &params);

        std::string name() const override
        {
            return name_;
        }
        const Bounds &bounds() const override
        {
            return bounds_;
        }
        Evaluation evaluate(std::span<const double> x) const override;

        /** The optimum x* (f(x*) = 0). */
        const Eigen::VectorXd &optimum() const
        {
            return optimum_;
        }

    private:
        double raw(const Eigen::VectorXd &z) const;

        std::string name_;
        Function function_;
        Bounds bounds_;
        Eigen::VectorXd optimum_;
        Eigen::VectorXd canonical_;
        Eigen::MatrixXd rotation_;
        bool rotated_;
    };
} // namespace junction::problems
