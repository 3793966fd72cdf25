#include "PythonComponents.h"

#include <cmath>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace junction::python
{
    namespace
    {
        py::object &budgetType()
        {
            static py::object *type = new py::object(); // never destroyed: outlives the interpreter
            return *type;
        }

        /** Runs f with the GIL; a Python exception becomes std::runtime_error "WHO: MESSAGE", except
            the budget's own exception, which becomes BudgetExhausted again. */
        template <class F> auto callPython(const std::string &who, F &&f)
        {
            py::gil_scoped_acquire gil;
            try
            {
                return f();
            }
            catch (py::error_already_set &e)
            {
                if (budgetType() && e.matches(budgetType()))
                    throw BudgetExhausted(who + ": budget exhausted");
                throw std::runtime_error(who + ": Python error: " + std::string(e.what()));
            }
            catch (py::cast_error &e)
            {
                throw std::runtime_error(who + ": " + std::string(e.what()));
            }
        }

        std::vector<double> vectorOf(const py::handle &object, const std::string &who, const char *what)
        {
            py::handle value = object;
            py::object called;
            if (PyCallable_Check(value.ptr()))
                value = called = value();
            try
            {
                return value.cast<std::vector<double>>();
            }
            catch (const py::cast_error &)
            {
                throw std::runtime_error(who + ": '" + what + "' must be a sequence of numbers");
            }
        }

        class PythonOptimizer : public Optimizer
        {
        public:
            PythonOptimizer(const ParamSet &params, std::shared_ptr<PyHandle> cls)
              : Optimizer(params)
            {
                instance_ =
                    callPython(name(), [&] { return std::make_shared<PyHandle>(cls->get()(parameterDict(params))); });
                stochastic_ =
                    callPython(name(),
                               [&]
                               {
                                   const py::object &o = instance_->get();
                                   return !py::hasattr(o, "is_stochastic") || o.attr("is_stochastic")().cast<bool>();
                               });
            }

            bool isStochastic() const override
            {
                return stochastic_;
            }

        protected:
            void search(ObservedProblem &problem, Rng &rng) const override
            {
                callPython(name(),
                           [&]
                           {
                               // Borrowed references: both outlive the call.
                               instance_->get().attr("search")(py::cast(&problem, py::return_value_policy::reference),
                                                               py::cast(&rng, py::return_value_policy::reference));
                           });
            }

        private:
            std::shared_ptr<PyHandle> instance_;
            bool stochastic_ = true;
        };

        class PythonProblem : public Problem
        {
        public:
            PythonProblem(const ParamSet &params, std::shared_ptr<PyHandle> cls)
              : name_(params.owner())
            {
                callPython(name_,
                           [&]
                           {
                               instance_ = std::make_shared<PyHandle>(cls->get()(parameterDict(params)));
                               const py::object &o = instance_->get();
                               if (!py::hasattr(o, "lower") || !py::hasattr(o, "upper"))
                                   throw std::runtime_error(name_ + ": a Python problem needs 'lower' and 'upper'");
                               bounds_.lower = vectorOf(o.attr("lower"), name_, "lower");
                               bounds_.upper = vectorOf(o.attr("upper"), name_, "upper");
                           });
                if (bounds_.lower.size() != bounds_.upper.size() || bounds_.lower.empty())
                    throw std::runtime_error(name_ + ": 'lower' and 'upper' must have one equal, positive length");
            }

            std::string name() const override
            {
                return name_;
            }
            const Bounds &bounds() const override
            {
                return bounds_;
            }
            ThreadSafety threadSafety() const override
            {
                return ThreadSafety::None; // the GIL serializes it anyway
            }
            Evaluation evaluate(std::span<const double> x) const override
            {
                return callPython(name_,
                                  [&]
                                  {
                                      const py::object out =
                                          instance_->get().attr("evaluate")(std::vector<double>(x.begin(), x.end()));
                                      Evaluation e;
                                      if (py::isinstance<py::tuple>(out))
                                      {
                                          const py::tuple t = out.cast<py::tuple>();
                                          if (t.size() < 1 || t.size() > 3)
                                              throw std::runtime_error(name_ +
                                                                       ": evaluate must return cost, (cost, feasible) "
                                                                       "or (cost, feasible, metrics)");
                                          e.cost = t[0].cast<double>();
                                          if (t.size() > 1)
                                              e.feasible = t[1].cast<bool>();
                                          if (t.size() > 2)
                                              e.metrics = t[2].cast<std::map<std::string, double>>();
                                      }
                                      else
                                          e.cost = out.cast<double>();
                                      return e;
                                  });
            }

        private:
            std::string name_;
            std::shared_ptr<PyHandle> instance_;
            Bounds bounds_;
        };
    } // namespace

    PyHandle::~PyHandle()
    {
        if (!Py_IsInitialized())
        {
            object_.release(); // the interpreter is gone: nothing left to free
            return;
        }
        py::gil_scoped_acquire gil;
        object_ = py::object();
    }

    ParamSet pythonParameters(const py::handle &cls, const std::string &owner)
    {
        ParamSet params(owner);
        if (!py::hasattr(cls, "parameters"))
            return params;
        const py::dict declared = cls.attr("parameters").cast<py::dict>();
        for (const auto &[key, value] : declared)
        {
            const std::string name = key.cast<std::string>();
            const py::tuple t = value.cast<py::tuple>();
            const std::string where = owner + ": parameter '" + name + "'";
            if (t.size() == 0)
                throw std::runtime_error(where + ": expected (default, ...)");
            const py::handle def = t[0];
            const std::string help = py::str(t[t.size() - 1]);
            if (py::isinstance<py::bool_>(def))
                params.declareBoolean(name, def.cast<bool>(), help);
            else if (py::isinstance<py::int_>(def) && t.size() == 4)
                params.declareInteger(name, def.cast<std::int64_t>(), t[1].cast<std::int64_t>(),
                                      t[2].cast<std::int64_t>(), help);
            else if (py::isinstance<py::float_>(def) && t.size() == 4)
                params.declareReal(name, def.cast<double>(), t[1].cast<double>(), t[2].cast<double>(), help);
            else if (py::isinstance<py::str>(def) && t.size() == 3)
                params.declareChoice(name, def.cast<std::string>(), t[1].cast<std::vector<std::string>>(), help);
            else
                throw std::runtime_error(where + ": expected (int or float default, lower, upper, help), "
                                                 "(bool default, help) or (str default, [choices], help)");
        }
        return params;
    }

    py::dict parameterDict(const ParamSet &params)
    {
        py::dict out;
        for (const ParamSpec &spec : params.specs())
        {
            const char *name = spec.name.c_str();
            switch (spec.type)
            {
            case ParamType::Real:
                out[name] = params.real(spec.name);
                break;
            case ParamType::Integer:
                out[name] = params.integer(spec.name);
                break;
            case ParamType::Boolean:
                out[name] = params.boolean(spec.name);
                break;
            default:
                out[name] = params.text(spec.name);
            }
        }
        return out;
    }

    void addPythonOptimizer(Registry<Optimizer> &registry, const std::string &name, const std::string &description,
                            py::object cls)
    {
        if (!py::hasattr(cls, "search"))
            throw std::invalid_argument(name + ": a Python optimizer class needs a search(problem, rng) method");
        const ParamSet declared = pythonParameters(cls, name); // checked once, now
        auto handle = std::make_shared<PyHandle>(std::move(cls));
        registry.add(
            name, description, [declared] { return declared; },
            [handle](const ParamSet &params) { return std::make_unique<PythonOptimizer>(params, handle); });
    }

    void addPythonProblem(Registry<Problem> &registry, const std::string &name, const std::string &description,
                          py::object cls)
    {
        if (!py::hasattr(cls, "evaluate"))
            throw std::invalid_argument(name + ": a Python problem class needs an evaluate(x) method");
        const ParamSet declared = pythonParameters(cls, name);
        auto handle = std::make_shared<PyHandle>(std::move(cls));
        registry.add(
            name, description, [declared] { return declared; },
            [handle](const ParamSet &params) { return std::make_unique<PythonProblem>(params, handle); });
    }

    py::object budgetExhaustedType()
    {
        return budgetType();
    }

    void setBudgetExhaustedType(py::object type)
    {
        budgetType() = std::move(type);
    }
} // namespace junction::python
