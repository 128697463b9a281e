#include "reductions/sat3_cnf.hpp"

#include <cadical.hpp>

#include <cstdlib>
#include <sstream>

#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::reductions {

namespace {
bool parse_int(const std::string& token, long long& value) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(token.c_str(), &end, 10);
  return errno == 0 && end && *end == '\0';
}
}  // namespace

Cnf3 parse_dimacs_3cnf(const std::string& text, const std::string& where) {
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  bool header = false;
  long long declared_clauses = 0;
  Cnf3 formula;
  std::vector<int> pending;
  auto at = [&](int n) { return where + ": line " + std::to_string(n); };
  while (std::getline(lines, line)) {
    ++line_number;
    std::istringstream tokens(line);
    std::string token;
    if (!(tokens >> token) || token[0] == 'c' || token[0] == '%') continue;
    if (token == "p") {
      std::string kind, k, m, extra;
      long long kv = 0, mv = 0;
      if (header) throw InputError(at(line_number), "a second problem line");
      if (!(tokens >> kind >> k >> m) || kind != "cnf" || !parse_int(k, kv) || !parse_int(m, mv) || (tokens >> extra))
        throw InputError(at(line_number), "expected the problem line \"p cnf <variables> <clauses>\"");
      if (kv < 1 || kv > 62 || mv < 0 || mv > 1000000)
        throw InputError(at(line_number), "variables must be in 1..62 and clauses in 0..10^6");
      formula.variables = int(kv), declared_clauses = mv, header = true;
      continue;
    }
    if (!header) throw InputError(at(line_number), "clause before the problem line \"p cnf ...\"");
    do {
      long long lit = 0;
      if (!parse_int(token, lit)) throw InputError(at(line_number), "\"" + token + "\" is not an integer literal");
      if (lit == 0) {
        if (pending.size() != 3)
          throw InputError(at(line_number), "clause " + std::to_string(formula.clauses.size() + 1) + " has " +
                                                std::to_string(pending.size()) + " literals; 3-SAT needs exactly 3");
        for (int i = 0; i < 3; ++i)
          for (int j = i + 1; j < 3; ++j)
            if (std::abs(pending[i]) == std::abs(pending[j]))
              throw InputError(at(line_number), "clause " + std::to_string(formula.clauses.size() + 1) +
                                                    " repeats variable " + std::to_string(std::abs(pending[i])) +
                                                    "; the 3 literals must be over distinct variables");
        formula.clauses.push_back({pending[0], pending[1], pending[2]});
        pending.clear();
        continue;
      }
      if (std::llabs(lit) > formula.variables)
        throw InputError(at(line_number), "literal " + token + " names a variable outside 1.." +
                                              std::to_string(formula.variables));
      pending.push_back(int(lit));
    } while (tokens >> token);
  }
  if (!header) throw InputError(where, "no problem line \"p cnf <variables> <clauses>\"");
  if (!pending.empty()) throw InputError(where, "the last clause is not terminated by 0");
  if ((long long)formula.clauses.size() != declared_clauses)
    throw InputError(where, "the problem line declares " + std::to_string(declared_clauses) + " clauses, found " +
                                std::to_string(formula.clauses.size()));
  return formula;
}

Cnf3 read_dimacs_3cnf(const std::filesystem::path& path) {
  return parse_dimacs_3cnf(support::read_file(path), path.string());
}

std::string to_dimacs(const Cnf3& formula) {
  std::ostringstream out;
  out << "p cnf " << formula.variables << " " << formula.clauses.size() << "\n";
  for (const auto& c : formula.clauses) out << c[0] << " " << c[1] << " " << c[2] << " 0\n";
  return out.str();
}

bool literal_true(int literal, const Assignment& assignment) {
  const bool value = assignment[std::size_t(std::abs(literal) - 1)];
  return literal > 0 ? value : !value;
}

bool satisfies(const Cnf3& formula, const Assignment& assignment) {
  if (assignment.size() != std::size_t(formula.variables)) return false;
  for (const auto& c : formula.clauses)
    if (!literal_true(c[0], assignment) && !literal_true(c[1], assignment) && !literal_true(c[2], assignment))
      return false;
  return true;
}

std::optional<Assignment> solve_with_cadical(const Cnf3& formula) {
  CaDiCaL::Solver solver;
  for (const auto& c : formula.clauses) {
    for (int lit : c) solver.add(lit);
    solver.add(0);
  }
  const int status = solver.solve();
  ensure(status == 10 || status == 20, "CaDiCaL returned neither SAT nor UNSAT");
  if (status == 20) return std::nullopt;
  Assignment a(std::size_t(formula.variables));
  for (int v = 1; v <= formula.variables; ++v) a[std::size_t(v - 1)] = solver.val(v) > 0;
  ensure(satisfies(formula, a), "CaDiCaL's model does not satisfy the formula");
  return a;
}

Assignment assignment_of_group(int variables, std::uint64_t group) {
  Assignment a(static_cast<std::size_t>(variables));
  for (int i = 0; i < variables; ++i) a[std::size_t(i)] = (group >> i) & 1;
  return a;
}

std::uint64_t group_of_assignment(const Assignment& assignment) {
  std::uint64_t g = 0;
  for (std::size_t i = 0; i < assignment.size(); ++i)
    if (assignment[i]) g |= std::uint64_t{1} << i;
  return g;
}

std::optional<Assignment> solve_by_enumeration(const Cnf3& formula) {
  ensure(formula.variables <= 30, "solve_by_enumeration: more than 30 variables");
  for (std::uint64_t g = 0; g < (std::uint64_t{1} << formula.variables); ++g) {
    Assignment a = assignment_of_group(formula.variables, g);
    if (satisfies(formula, a)) return a;
  }
  return std::nullopt;
}

}  // namespace footlab::reductions
