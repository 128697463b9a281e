#include "automata/stepping.hpp"

#include <cmath>
#include <deque>
#include <map>
#include <tuple>

#include "support/error.hpp"

namespace footlab::automata {

namespace {
Rational reduce_angle(Rational a) {
  // a mod 2, in [0, 2)
  mpz_class q;
  mpz_fdiv_q(q.get_mpz_t(), a.get_num_mpz_t(), a.get_den_mpz_t());  // floor(a)
  mpz_class k = q >= 0 ? mpz_class(q / 2) : mpz_class((q - 1) / 2);
  Rational r = a - Rational(2 * k);
  if (r >= 2) r -= 2;
  if (r < 0) r += 2;
  r.canonicalize();
  return r;
}

// cos and sin of pi * a (a in [0, 2)), exact at multiples of 1/2, and exactly opposite at a and
// a + 1: the half turn of Def. 2.2.4 negates every snapped displacement, bit for bit.
void cos_sin_pi(const Rational& a, long double& c, long double& s) {
  if (a >= 1) {
    cos_sin_pi(Rational(a - 1), c, s);
    c = -c;
    s = -s;
    return;
  }
  const Rational twice = a * 2;
  if (twice.get_den() == 1) {
    const long k = static_cast<long>(mpz_class(twice.get_num() % 4).get_si());
    static const int cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    c = cs[(k + 4) % 4][0];
    s = cs[(k + 4) % 4][1];
    return;
  }
  const long double angle = 3.141592653589793238462643383279502884L * static_cast<long double>(a.get_d());
  c = std::cos(angle);
  s = std::sin(angle);
}

// Nearest integer, ties away from zero; a tie is recognised up to a relative 1e-12 so that
// (say) 0.5 computed as 0.4999999999999 still rounds like the exact value.
long long snap(long double v) {
  const long double f = std::floor(v);
  const long double frac = v - f;
  if (std::fabs(frac - 0.5L) <= 1e-12L * std::max<long double>(1, std::fabs(v)))
    return static_cast<long long>(v >= 0 ? f + 1 : f);
  return static_cast<long long>(std::llround(v));
}
}  // namespace

Rational parse_angle(const support::JsonField& f) {
  if (f.json().is_number_integer()) return reduce_angle(Rational(static_cast<long>(f.as_int64())));
  if (!f.json().is_string()) f.fail("expected an angle in units of pi: \"p/q\", \"p\" or an integer");
  const std::string text = f.as_string();
  const size_t slash = text.find('/');
  auto num = support::parse_bigint(text.substr(0, slash));
  auto den = slash == std::string::npos ? std::optional<BigInt>(BigInt(1)) : support::parse_bigint(text.substr(slash + 1));
  if (!num || !den || *den <= 0) f.fail("expected an angle in units of pi: \"p/q\" with q > 0, found '" + text + "'");
  Rational r(*num, *den);
  r.canonicalize();
  return reduce_angle(r);
}

std::string format_angle(const Rational& theta) { return theta.get_str(); }

SteppingCapabilities stepping_from_json(const support::JsonField& root) {
  root.expect_keys({"postures", "sequences", "initial"});
  SteppingCapabilities caps;
  const support::JsonField postures = root["postures"];
  postures.expect_object();
  std::map<std::string, size_t> index;
  for (auto it = postures.json().begin(); it != postures.json().end(); ++it) {
    const support::JsonField p = postures[it.key()];
    p.expect_keys({"u", "v", "psi"});
    index[it.key()] = caps.postures.size();
    caps.postures.push_back(Posture{it.key(), p["u"].as_double(), p["v"].as_double(), parse_angle(p["psi"])});
  }
  if (caps.postures.empty()) postures.fail("expected at least one posture");
  auto posture_of = [&](const support::JsonField& f) {
    auto it = index.find(f.as_string());
    if (it == index.end()) f.fail("unknown posture '" + f.as_string() + "'");
    return it->second;
  };
  const support::JsonField sequences = root["sequences"];
  for (size_t i = 0; i < sequences.size(); ++i) {
    const support::JsonField s = sequences[i];
    s.expect_keys({"from", "to", "x", "y", "theta"});
    caps.sequences.push_back(TwoStepSequence{posture_of(s["from"]), posture_of(s["to"]), s["x"].as_double(),
                                             s["y"].as_double(), parse_angle(s["theta"]),
                                             "sequences[" + std::to_string(i) + "]", 0});
  }
  if (auto init = root.find("initial")) {
    init->expect_keys({"posture", "theta"});
    caps.initial_posture = posture_of((*init)["posture"]);
    if (init->has("theta")) caps.initial_theta = parse_angle((*init)["theta"]);
  }
  return caps;
}

SteppingCapabilities read_stepping(const std::filesystem::path& path) {
  const support::Json doc = support::read_json_file(path);
  return stepping_from_json(support::JsonField(doc, support::json_root_name(path)));
}

SteppingMachine stepping_to_machine(const SteppingCapabilities& caps, double resolution, std::size_t max_states,
                                    const std::string& angles_where) {
  if (!(resolution > 0) || !std::isfinite(resolution)) throw InputError("--resolution", "expected a number > 0");
  SteppingMachine out;
  out.resolution = resolution;
  // States in breadth-first order of discovery from the initial posture (Fig. 2.2, right).
  std::map<std::pair<size_t, Rational>, StateId> state_of;
  std::deque<std::pair<size_t, Rational>> queue;
  auto visit = [&](size_t posture, const Rational& theta) {
    auto key = std::make_pair(posture, theta);
    auto it = state_of.find(key);
    if (it != state_of.end()) return it->second;
    if (state_of.size() == max_states)
      throw InputError(angles_where, "the orientations generate more than " + std::to_string(max_states) +
                                         " states (angles with large denominators)");
    const StateId q = out.machine.add_state(caps.postures[posture].name + "@" + format_angle(theta));
    state_of.emplace(key, q);
    out.posture.push_back(posture);
    out.theta.push_back(theta);
    queue.push_back(key);
    return q;
  };
  visit(caps.initial_posture, reduce_angle(caps.initial_theta));
  std::map<std::tuple<StateId, long long, long long, StateId>, TransitionId> seen;
  while (!queue.empty()) {
    const auto [posture, theta] = queue.front();
    queue.pop_front();
    const StateId from = state_of.at({posture, theta});
    long double c = 0, s = 0;
    cos_sin_pi(theta, c, s);
    for (std::size_t i = 0; i < caps.sequences.size(); ++i) {
      const TwoStepSequence& seq = caps.sequences[i];
      if (seq.from != posture) continue;
      const StateId to = visit(seq.to, reduce_angle(theta + seq.theta));
      // Displacement rotated into the absolute frame (the left foot's orientation theta).
      const long double X = c * seq.x - s * seq.y, Y = s * seq.x + c * seq.y;
      const long long nx = snap(X / resolution), ny = snap(Y / resolution);
      if (!seen.emplace(std::make_tuple(from, nx, ny, to), out.machine.transition_count()).second) {
        ++out.merged;
        continue;
      }
      const double error = static_cast<double>(std::hypot(X - nx * static_cast<long double>(resolution),
                                                          Y - ny * static_cast<long double>(resolution)));
      out.machine.add_transition(from, BigInt(std::to_string(nx)), BigInt(std::to_string(ny)), to);
      out.snapping_error.push_back(error);
      out.sequence.push_back(i);
      out.max_snapping_error = std::max(out.max_snapping_error, error);
    }
  }
  // The half turn about the reference foot, when it maps states to states (Def. 2.2.4).
  std::vector<StateId> half_turn(out.machine.state_count());
  for (const auto& [key, q] : state_of) {
    auto it = state_of.find({key.first, reduce_angle(key.second + 1)});
    if (it == state_of.end()) return out;
    half_turn[q] = it->second;
  }
  out.machine.uturn = std::move(half_turn);
  return out;
}

}  // namespace footlab::automata
