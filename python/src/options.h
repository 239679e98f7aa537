// trace()'s keyword arguments read into the command line's options, checked against the
// parameter table and the loader's ranges with the command line's messages.
#pragma once

#include <pybind11/pybind11.h>

#include "cli_options.h"

namespace tutrace::python {

// `from_path`: the masks are a folder or a pattern, so the loader's options apply.
// Throws pybind11::type_error for an unknown name (the message lists the valid ones)
// or a value of the wrong type, pybind11::value_error for a value out of range.
cli::Options optionsFromKeywords(const pybind11::dict& keywords, bool from_path);

// Every keyword trace() accepts, in the order the message lists them.
std::vector<std::string> keywordNames();

}  // namespace tutrace::python
