#pragma once
// Optimizers and problems written in Python, behind the C++ contracts (Optimizer.h, Problem.h), so that
// solve, studies and the conformance suite use them through the one registry. A Python class declares
// its parameters in a `parameters` dict (name -> (default, lower, upper, help) for numbers, (default,
// help) for booleans, (default, [choices], help) for choices); the registry validates values as for
// any built-in and passes them to the constructor as a dict. Every call into Python holds the GIL;
// a Python exception becomes a C++ error naming the component (BudgetExhausted stays itself).

#include "junction/framework/Optimizer.h"
#include "junction/framework/Problem.h"
#include "junction/framework/Registry.h"

#include <memory>
#include <pybind11/pybind11.h>

namespace junction::python
{
    /** A Python object that may outlive the caller's GIL: released under the GIL. */
    class PyHandle
    {
    public:
        explicit PyHandle(pybind11::object object)
          : object_(std::move(object))
        {
        }
        ~PyHandle();
        PyHandle(const PyHandle &) = delete;
        PyHandle &operator=(const PyHandle &) = delete;
        const pybind11::object &get() const
        {
            return object_;
        }

    private:
        pybind11::object object_;
    };

    /** The ParamSet a Python class declares in its `parameters` attribute (none: no parameters). */
    ParamSet pythonParameters(const pybind11::handle &cls, const std::string &owner);
    /** The final values of a ParamSet as a Python dict of bool, int, float or str. */
    pybind11::dict parameterDict(const ParamSet &params);

    /** Adds the Python optimizer class `cls` (methods search(problem, rng), optionally
        is_stochastic()) to the registry under `name`. */
    void addPythonOptimizer(Registry<Optimizer> &registry, const std::string &name, const std::string &description,
                            pybind11::object cls);
    /** Adds the Python problem class `cls` (attributes or methods lower, upper; evaluate(x) returning
        a cost or (cost, feasible) or (cost, feasible, metrics)). */
    void addPythonProblem(Registry<Problem> &registry, const std::string &name, const std::string &description,
                          pybind11::object cls);

    /** The Python exception type raised when an evaluation is refused because the budget is spent. */
    pybind11::object budgetExhaustedType();
    void setBudgetExhaustedType(pybind11::object type);
} // namespace junction::python
