// The Result and Shape classes of the module.
#pragma once

#include <pybind11/pybind11.h>

namespace tutrace::python {

void bindResult(pybind11::module_& module);

}  // namespace tutrace::python
