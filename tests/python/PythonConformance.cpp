// The optimizer conformance suite (tests/optimizers/test_conformance.cpp, compiled again into
// test_python_conformance) run on the optimizer written in Python, examples/python/pyde.py: an
// embedded interpreter imports the built module `junction`, registers the optimizer there, and its
// registry entry is added to the suite's registry beside random-search (the suite's baseline).

#include "DeTestSupport.h"

#include <pybind11/embed.h>

namespace py = pybind11;

namespace junction::test
{
    void registerPythonOptimizers(Registry<Optimizer> &registry)
    {
        // Never finalized: registry entries hold Python classes until the process ends.
        static py::scoped_interpreter *interpreter = new py::scoped_interpreter();
        (void)interpreter;
        {
            py::module_ sys = py::module_::import("sys");
            sys.attr("path").attr("insert")(0, JUNCTION_PYTHON_DIR);
            sys.attr("path").attr("insert")(0, JUNCTION_SOURCE_DIR "/examples/python");
            py::module_ junction = py::module_::import("junction");
            const std::string name = py::module_::import("pyde").attr("register")().cast<std::string>();
            const auto *python = static_cast<const Registry<Optimizer> *>(
                junction.attr("_optimizer_registry")().cast<py::capsule>().get_pointer());
            Registry<Optimizer> builtins("optimizer");
            registerBuiltinOptimizers(builtins);
            for (const auto *entry : {&builtins.entry("random-search"), &python->entry(name)})
                registry.add(entry->name, entry->description, entry->schema, entry->build, entry->preset);
        }
        // Every thread (this one included) takes the GIL when it calls into Python.
        static py::gil_scoped_release *release = new py::gil_scoped_release();
        (void)release;
    }
} // namespace junction::test
