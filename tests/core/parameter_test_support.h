// Values to change a parameter of the table to, for tests that loop over its rows.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tutrace/parameters.h"

namespace tutrace::testing {

// An accepted value of `p` near `value` and different from it: the next choice, the
// other switch position, or a step of a quarter (at least 1 for integers, 0.5 else).
inline double otherValue(const Parameter& p, double value) {
  switch (p.type) {
    case ParameterType::Choice: return std::fmod(value + 1.0, static_cast<double>(p.choices.size()));
    case ParameterType::Switch: return value != 0.0 ? 0.0 : 1.0;
    case ParameterType::Real:
    case ParameterType::Integer: break;
  }
  const bool integer = p.type == ParameterType::Integer;
  double step = std::max(std::abs(value) * 0.25, integer ? 1.0 : 0.5);
  if (integer) step = std::round(step);
  const double up = value + step;
  return up <= p.max ? up : std::max(p.min, value - std::min(step, (p.max - p.min) * 0.5));
}

// Values `p` must refuse: NaN, infinities, huge and just outside its range.
inline std::vector<std::string> refusedTexts(const Parameter& p) {
  if (p.type == ParameterType::Choice) return {"nonsense", ""};
  std::vector<std::string> texts = {"nan", "inf", "-inf", "1.7e308", "-1.7e308", "1e400", formatNumber(p.max * 2 + 1),
                                    formatNumber(p.min - 1), "0x10", "3px"};
  if (p.type == ParameterType::Integer) texts.push_back(formatNumber(p.min + 0.5));
  return texts;
}

}  // namespace tutrace::testing
