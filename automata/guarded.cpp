#include "automata/guarded.hpp"

#include <algorithm>
#include <cctype>

#include "support/error.hpp"

namespace footlab::automata {

bool GuardFormula::holds(const BigInt& x, const BigInt& y) const {
  switch (kind) {
    case Kind::truth: return true;
    case Kind::x_zero: return sgn(x) == 0;
    case Kind::y_zero: return sgn(y) == 0;
    case Kind::negation: return !operands[0].holds(x, y);
    case Kind::conjunction: return operands[0].holds(x, y) && operands[1].holds(x, y);
  }
  return false;
}

std::string GuardFormula::str() const {
  switch (kind) {
    case Kind::truth: return "true";
    case Kind::x_zero: return "x=0";
    case Kind::y_zero: return "y=0";
    case Kind::negation: {
      const Kind k = operands[0].kind;
      if (k == Kind::x_zero) return "x!=0";
      if (k == Kind::y_zero) return "y!=0";
      return k == Kind::conjunction ? "!(" + operands[0].str() + ")" : "!" + operands[0].str();
    }
    case Kind::conjunction: return operands[0].str() + " & " + operands[1].str();
  }
  return "?";
}

namespace {
class FormulaParser {
 public:
  FormulaParser(const std::string& text, const std::string& where) : s_(text), where_(where) {}
  // Formulas are parsed, evaluated and freed recursively: their text is bounded, and so is the
  // nesting of '!' and '(' (a conjunction chain of the longest text is a few thousand deep at most).
  static constexpr std::size_t kMaxLength = 4096, kMaxNesting = 64;
  GuardFormula parse() {
    if (s_.size() > kMaxLength)
      throw InputError(where_, "guard formula of " + std::to_string(s_.size()) + " characters, more than " +
                                   std::to_string(kMaxLength));
    GuardFormula f = conjunction();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + s_.substr(i_) + "'");
    return f;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw InputError(where_, "guard formula '" + s_ + "': " + what +
                                 " (grammar: true | x=0 | y=0 | !phi | phi & phi, Def. 2.3.1)");
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(const std::string& token) {
    skip();
    std::size_t j = i_;
    for (char c : token) {  // tokens match with blanks anywhere inside them ("x = 0")
      while (j < s_.size() && std::isspace(static_cast<unsigned char>(s_[j]))) ++j;
      if (j >= s_.size() || s_[j] != c) return false;
      ++j;
    }
    i_ = j;
    return true;
  }
  GuardFormula conjunction() {
    GuardFormula f = unary();
    while (eat("&")) {
      GuardFormula g;
      g.kind = GuardFormula::Kind::conjunction;
      g.operands = {std::move(f), unary()};
      f = std::move(g);
    }
    return f;
  }
  static GuardFormula negate(GuardFormula f) {
    GuardFormula g;
    g.kind = GuardFormula::Kind::negation;
    g.operands = {std::move(f)};
    return g;
  }
  GuardFormula unary() {
    if (eat("x!=0")) return negate(atom(GuardFormula::Kind::x_zero));
    if (eat("y!=0")) return negate(atom(GuardFormula::Kind::y_zero));
    if (eat("!")) {
      const Nesting nested(*this);
      return negate(unary());
    }
    if (eat("(")) {
      const Nesting nested(*this);
      GuardFormula f = conjunction();
      if (!eat(")")) fail("missing ')'");
      return f;
    }
    if (eat("true")) return atom(GuardFormula::Kind::truth);
    if (eat("x=0")) return atom(GuardFormula::Kind::x_zero);
    if (eat("y=0")) return atom(GuardFormula::Kind::y_zero);
    skip();
    fail(i_ < s_.size() ? "unexpected '" + s_.substr(i_) + "'" : "unexpected end");
  }
  static GuardFormula atom(GuardFormula::Kind k) {
    GuardFormula f;
    f.kind = k;
    return f;
  }
  struct Nesting {
    explicit Nesting(FormulaParser& p) : parser(p) {
      if (++parser.depth_ > kMaxNesting) parser.fail("nested deeper than " + std::to_string(kMaxNesting) + " levels");
    }
    ~Nesting() { --parser.depth_; }
    FormulaParser& parser;
  };
  const std::string& s_;
  const std::string& where_;
  std::size_t i_ = 0, depth_ = 0;
};
}  // namespace

GuardFormula parse_guard_formula(const std::string& text, const std::string& where) {
  return FormulaParser(text, where).parse();
}

bool StateGuard::allows(const BigInt& x, const BigInt& y) const {
  switch (kind) {
    case Kind::none: return true;
    case Kind::formula: return formula.holds(x, y);
    case Kind::finite: return !std::binary_search(forbidden.begin(), forbidden.end(), std::make_pair(x, y));
  }
  return true;
}

bool Guards::any() const {
  return std::any_of(of_state.begin(), of_state.end(), [](const StateGuard& g) { return g.kind != StateGuard::Kind::none; });
}
bool Guards::all_finite() const {
  return std::none_of(of_state.begin(), of_state.end(),
                      [](const StateGuard& g) { return g.kind == StateGuard::Kind::formula; });
}
BigInt Guards::obstacle_radius() const {
  BigInt d = 0;
  for (const StateGuard& g : of_state)
    for (const auto& [x, y] : g.forbidden) d = std::max({d, BigInt(abs(x)), BigInt(abs(y))});
  return d;
}

Guards guards_from_json(const Machine& m, const support::Json& json, const std::string& where) {
  Guards guards;
  guards.of_state.resize(m.state_count());
  if (json.is_null()) return guards;
  const support::JsonField root(json, where + ": guards");
  root.expect_object();
  for (auto it = json.begin(); it != json.end(); ++it) {
    const support::JsonField field = root[it.key()];
    auto q = m.find_state(it.key());
    if (!q) field.fail("guard on unknown state '" + it.key() + "'");
    StateGuard& g = guards.of_state[*q];
    if (field.json().is_string()) {
      g.kind = StateGuard::Kind::formula;
      g.formula = parse_guard_formula(field.as_string(), field.where());
    } else if (field.json().is_array()) {
      g.kind = StateGuard::Kind::finite;
      const std::size_t n = field.size();
      for (std::size_t i = 0; i < n; ++i) {
        const support::JsonField point = field[i];
        if (point.size() != 2) point.fail("expected a forbidden point [x, y]");
        g.forbidden.emplace_back(point[0].as_bigint(), point[1].as_bigint());
      }
      std::sort(g.forbidden.begin(), g.forbidden.end());
      g.forbidden.erase(std::unique(g.forbidden.begin(), g.forbidden.end()), g.forbidden.end());
    } else {
      field.fail("expected a formula string (zero-test guard) or a list of forbidden points (finite guard)");
    }
  }
  return guards;
}

Guards machine_guards(const Machine& m, const std::string& where) { return guards_from_json(m, m.guards, where); }

support::Json guards_to_json(const Machine& m, const Guards& guards) {
  support::Json j = support::Json::object();
  for (StateId q = 0; q < guards.of_state.size(); ++q) {
    const StateGuard& g = guards.of_state[q];
    if (g.kind == StateGuard::Kind::formula) j[m.state_name(q)] = g.formula.str();
    if (g.kind == StateGuard::Kind::finite) {
      support::Json points = support::Json::array();
      for (const auto& [x, y] : g.forbidden) points.push_back({x.get_str(), y.get_str()});
      j[m.state_name(q)] = std::move(points);
    }
  }
  return j;
}

std::string to_string(GuardedRun::Stop s) {
  switch (s) {
    case GuardedRun::Stop::steps: return "steps";
    case GuardedRun::Stop::halted: return "halted";
    case GuardedRun::Stop::nondeterministic: return "nondeterministic";
  }
  return "?";
}

GuardedRun run_guarded(const Machine& m, const Guards& guards, const Configuration& from, std::uint64_t steps) {
  if (!guards.allows(from))
    throw InputError("--from", "the configuration " + format_configuration(m, from) + " is forbidden by its guard");
  const auto out = m.outgoing();
  GuardedRun run;
  run.trace.push_back(from);
  for (std::uint64_t s = 0; s < steps; ++s) {
    const Configuration& c = run.trace.back();
    std::vector<TransitionId> enabled;
    for (TransitionId t : out[c.state]) {
      const Transition& tr = m.transition(t);
      if (guards.allows(Configuration{tr.to, c.x + tr.dx, c.y + tr.dy})) enabled.push_back(t);
    }
    if (enabled.empty()) {
      run.stop = GuardedRun::Stop::halted;
      return run;
    }
    if (enabled.size() > 1) {
      run.stop = GuardedRun::Stop::nondeterministic;
      run.choices = std::move(enabled);
      return run;
    }
    const Transition& tr = m.transition(enabled[0]);
    run.taken.push_back(enabled[0]);
    run.trace.push_back(Configuration{tr.to, c.x + tr.dx, c.y + tr.dy});
  }
  return run;
}

support::Json guarded_run_to_json(const Machine& m, const GuardedRun& run) {
  support::Json trace = support::Json::array();
  for (const Configuration& c : run.trace) trace.push_back(configuration_to_json(m, c));
  support::Json choices = support::Json::array();
  for (TransitionId t : run.choices) {
    const Transition& tr = m.transition(t);
    choices.push_back({m.state_name(tr.from), tr.dx.get_str(), tr.dy.get_str(), m.state_name(tr.to)});
  }
  return {{"steps", run.taken.size()}, {"stop", to_string(run.stop)}, {"trace", std::move(trace)},
          {"choices", std::move(choices)}};
}

namespace {
// Is some configuration (state, base + k D), 0 <= k < n, forbidden by the state's guard?
bool family_forbidden(const StateGuard& g, const BigInt& bx, const BigInt& by, const BigInt& Dx, const BigInt& Dy,
                      const BigInt& n) {
  if (g.kind == StateGuard::Kind::none) return false;
  const bool moving = sgn(Dx) != 0 || sgn(Dy) != 0;
  if (!moving) return !g.allows(bx, by);
  auto in_range = [&](const BigInt& k) { return sgn(k) >= 0 && k < n; };
  // The k with base + k D = (px, py), if any.
  auto solve = [&](const BigInt& px, const BigInt& py) -> std::optional<BigInt> {
    const BigInt ex = px - bx, ey = py - by;
    BigInt k;
    if (sgn(Dx) != 0) {
      if (!mpz_divisible_p(ex.get_mpz_t(), Dx.get_mpz_t())) return std::nullopt;
      k = ex / Dx;
      if (k * Dy != ey) return std::nullopt;
    } else {
      if (sgn(ex) != 0 || !mpz_divisible_p(ey.get_mpz_t(), Dy.get_mpz_t())) return std::nullopt;
      k = ey / Dy;
    }
    return k;
  };
  if (g.kind == StateGuard::Kind::finite) {
    for (const auto& [px, py] : g.forbidden) {
      auto k = solve(px, py);
      if (k && in_range(*k)) return true;
    }
    return false;
  }
  // Formula: its atoms change value only where x = 0 or y = 0 on the line.
  std::vector<BigInt> ks;
  for (int axis = 0; axis < 2; ++axis) {
    const BigInt& b = axis ? by : bx;
    const BigInt& d = axis ? Dy : Dx;
    if (sgn(d) != 0 && mpz_divisible_p(b.get_mpz_t(), d.get_mpz_t())) {
      BigInt k = -b / d;
      if (in_range(k)) ks.push_back(k);
    }
  }
  for (long k = 0; k < 3; ++k) {
    const BigInt kk = k;
    if (in_range(kk) && std::find(ks.begin(), ks.end(), kk) == ks.end()) {
      ks.push_back(kk);
      break;
    }
  }
  for (const BigInt& k : ks)
    if (!g.formula.holds(bx + k * Dx, by + k * Dy)) return true;
  return false;
}
}  // namespace

WitnessCheck check_guarded_witness(const Machine& m, const Guards& guards, const Configuration& source,
                                   const Configuration& target, const Witness& w) {
  WitnessCheck plain = check_witness(m, source, target, w);
  if (!plain.ok) return plain;
  auto failed = [](std::string why) { return WitnessCheck{false, std::move(why)}; };
  Configuration at = source;
  if (!guards.allows(at)) return failed("the source configuration is forbidden");
  std::size_t next_cycle = 0;
  for (std::size_t p = 0; p <= w.walk.size(); ++p) {
    for (; next_cycle < w.cycles.size() && w.cycles[next_cycle].position == p; ++next_cycle) {
      const CycleInsertion& c = w.cycles[next_cycle];
      BigInt Dx = 0, Dy = 0;
      for (TransitionId t : c.cycle) Dx += m.transition(t).dx, Dy += m.transition(t).dy;
      BigInt ox = 0, oy = 0;
      for (std::size_t j = 0; j < c.cycle.size(); ++j) {
        const Transition& tr = m.transition(c.cycle[j]);
        ox += tr.dx;
        oy += tr.dy;
        if (family_forbidden(guards.of_state[tr.to], at.x + ox, at.y + oy, Dx, Dy, c.repetitions))
          return failed("cycles[" + std::to_string(next_cycle) + "]: a repetition of transition " + std::to_string(j) +
                        " enters a forbidden configuration of " + m.state_name(tr.to));
      }
      at.x += c.repetitions * Dx;
      at.y += c.repetitions * Dy;
    }
    if (p == w.walk.size()) break;
    const Transition& tr = m.transition(w.walk[p]);
    at = Configuration{tr.to, at.x + tr.dx, at.y + tr.dy};
    if (!guards.allows(at))
      return failed("walk[" + std::to_string(p) + "]: enters the forbidden configuration " + format_configuration(m, at));
  }
  return WitnessCheck{true, ""};
}

}  // namespace footlab::automata
