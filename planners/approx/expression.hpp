#pragma once
// Functions C: box -> R written as muparser expressions over x1 ... xm, e.g.
// "0.5 - sqrt(x1^2 + x2^2)". One parser per function object: not shareable across threads
// (make one per thread).
#include <memory>
#include <string>

#include "planners/approx/approximator.hpp"

namespace footlab::planners::approx {

// InputError naming `where` for a syntax error or a variable other than x1 ... x<dimension>.
Function expression_function(const std::string& expression, std::size_t dimension, const std::string& where);

// "@name" names a built-in test function (test_functions.hpp), anything else is an expression.
Function function_from_text(const std::string& text, std::size_t dimension, const std::string& where);

}  // namespace footlab::planners::approx
