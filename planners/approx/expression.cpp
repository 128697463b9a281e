#include "planners/approx/expression.hpp"

#include <vector>

#include <muParser.h>

#include "planners/approx/test_functions.hpp"
#include "support/error.hpp"

namespace footlab::planners::approx {

namespace {

struct ParsedExpression {
  mu::Parser parser;
  std::vector<double> variables;
};

}  // namespace

Function expression_function(const std::string& expression, std::size_t dimension, const std::string& where) {
  auto parsed = std::make_shared<ParsedExpression>();
  parsed->variables.assign(dimension, 0.0);
  try {
    for (std::size_t i = 0; i < dimension; ++i) {
      std::string name = "x";
      name += std::to_string(i + 1);  // not "x" + ...: GCC 12 warns falsely (-Wrestrict) on that
      parsed->parser.DefineVar(name, &parsed->variables[i]);
    }
    parsed->parser.SetExpr(expression);
    parsed->parser.Eval();  // parses now, so that errors surface here and not at a sample
    if (parsed->parser.GetNumResults() != 1) throw InputError(where, "the expression must have exactly one result");
  } catch (const mu::Parser::exception_type& e) {
    throw InputError(where, "'" + expression + "': " + e.GetMsg() + " (the variables are x1 ... x" +
                                std::to_string(dimension) + ")");
  }
  return [parsed](const double* x) {
    for (std::size_t i = 0; i < parsed->variables.size(); ++i) parsed->variables[i] = x[i];
    return parsed->parser.Eval();
  };
}

Function function_from_text(const std::string& text, std::size_t dimension, const std::string& where) {
  if (!text.empty() && text[0] == '@') {
    const TestFunction& t = test_function(text.substr(1), where);
    if (t.box.dimension() != dimension)
      throw InputError(where, "'" + text + "' is a function of " + std::to_string(t.box.dimension()) +
                                  " variables, the box has " + std::to_string(dimension));
    return t.function;
  }
  return expression_function(text, dimension, where);
}

}  // namespace footlab::planners::approx
