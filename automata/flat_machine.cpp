#include "automata/flat_machine.hpp"

#include <algorithm>
#include <limits>

#include "support/error.hpp"

namespace footlab::automata {

namespace {
bool fits_62_bits(const BigInt& v) {
  // |v| < 2^62: at most one limb, below 2^62 (GMP limbs are 64 bits here).
  const mpz_srcptr z = v.get_mpz_t();
  return mpz_size(z) == 0 || (mpz_size(z) == 1 && mpz_getlimbn(z, 0) < (mp_limb_t(1) << 62));
}
}  // namespace

FlatMachine::FlatMachine(const Machine& m) : machine(&m), states(m.state_count()) {
  const auto& ts = m.transitions();
  const std::size_t n = ts.size();
  ensure(n < std::numeric_limits<std::uint32_t>::max() && states < (std::size_t(1) << 30),
         "FlatMachine: more than 2^32 transitions or 2^30 states");
  // Pass 1 counts the degrees (and whether every weight fits), pass 2 places the edges.
  out_begin.assign(states + 1, 0);
  in_begin.assign(states + 1, 0);
  for (const Transition& t : ts) {
    ++out_begin[t.from + 1];
    ++in_begin[t.to + 1];
    small = small && fits_62_bits(t.dx) && fits_62_bits(t.dy);
  }
  for (std::size_t q = 0; q < states; ++q) {
    out_begin[q + 1] += out_begin[q];
    in_begin[q + 1] += in_begin[q];
  }
  to.resize(n);
  id.resize(n);
  parity.resize(n);
  in_from.resize(n);
  if (small) {
    dx.resize(n);
    dy.resize(n);
  }
  std::vector<std::uint32_t> out_fill(out_begin.begin(), out_begin.end() - 1);
  std::vector<std::uint32_t> in_fill(in_begin.begin(), in_begin.end() - 1);
  for (std::size_t t = 0; t < n; ++t) {
    const Transition& tr = ts[t];
    const std::uint32_t e = out_fill[tr.from]++;
    to[e] = static_cast<std::uint32_t>(tr.to);
    id[e] = static_cast<std::uint32_t>(t);
    parity[e] = static_cast<std::uint8_t>(mpz_odd_p(tr.dx.get_mpz_t()) | (mpz_odd_p(tr.dy.get_mpz_t()) << 1));
    if (small) {
      dx[e] = tr.dx.get_si();
      dy[e] = tr.dy.get_si();
    }
    in_from[in_fill[tr.to]++] = static_cast<std::uint32_t>(tr.from);
  }
}

StateId FlatMachine::from(std::uint32_t edge) const {
  return static_cast<StateId>(std::upper_bound(out_begin.begin(), out_begin.end(), edge) - out_begin.begin() - 1);
}

BigInt FlatMachine::weight_x(std::uint32_t e) const {
  return small ? BigInt(static_cast<long>(dx[e])) : machine->transition(id[e]).dx;
}

BigInt FlatMachine::weight_y(std::uint32_t e) const {
  return small ? BigInt(static_cast<long>(dy[e])) : machine->transition(id[e]).dy;
}

long scan_weights(const Machine& m) {
  long parity = 0;
  for (const Transition& t : m.transitions()) parity += mpz_odd_p(t.dx.get_mpz_t()) + mpz_odd_p(t.dy.get_mpz_t());
  return parity;
}

}  // namespace footlab::automata
