#pragma once
// The test functions of the claim thm-3.3.1 (2 to 6 dimensions), also reachable from the CLI
// as --function @name.
#include <string>
#include <vector>

#include "planners/approx/approximator.hpp"
#include "planners/approx/box.hpp"

namespace footlab::planners::approx {

struct TestFunction {
  std::string name;
  std::string description;
  Box box;
  Function function;  // thread-safe (pure)
  // A good setting of Algorithm 2 for it (the thesis's remark on distance functions).
  double positive_probability = 0.5;
};

const std::vector<TestFunction>& test_functions();
const TestFunction& test_function(const std::string& name, const std::string& where);  // InputError if unknown

}  // namespace footlab::planners::approx
