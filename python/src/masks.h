// NumPy masks (2-D, C-contiguous uint8, nonzero = inside) as Tutrace's 1-bit masks.
#pragma once

#include <pybind11/numpy.h>

#include <vector>

#include "tutrace/bitmask.h"

namespace tutrace::python {

using MaskArray = pybind11::array_t<std::uint8_t, pybind11::array::c_style | pybind11::array::forcecast>;

// Throws pybind11::value_error for an array that is not 2-D.
BitMask bitMaskFromArray(const MaskArray& array, std::size_t index);

}  // namespace tutrace::python
