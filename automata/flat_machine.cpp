#include "automata/flat_machine.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "support/error.hpp"

namespace footlab::automata {

namespace {
bool fits_62_bits(const BigInt& v) {
  // |v| < 2^62: at most one limb, below 2^62 (GMP limbs are 64 bits here).
  const mpz_srcptr z = v.get_mpz_t();
  return mpz_size(z) == 0 || (mpz_size(z) == 1 && mpz_getlimbn(z, 0) < (mp_limb_t(1) << 62));
}
}  // namespace

namespace {
// Stable least-significant-digit radix sort of `records` by a state id below `states`, in
// digits of at most 11 bits: every scatter writes to at most 2048 places at a time, whose
// cache lines stay resident, where a one-pass counting sort by state would write to one place
// per state (a cache miss per record once the machine outgrows the caches).
template <class Record, class Key>
void sort_by_state(std::vector<Record>& records, std::size_t states, Key key) {
  unsigned bits = 1;
  while ((std::size_t(1) << bits) < states) ++bits;
  const unsigned passes = (bits + 10) / 11, digit = (bits + passes - 1) / passes;
  const std::uint32_t mask = (std::uint32_t(1) << digit) - 1;
  std::vector<Record> buffer(records.size());
  std::vector<std::uint32_t> next(std::size_t(1) << digit);
  for (unsigned pass = 0, shift = 0; pass < passes; ++pass, shift += digit) {
    std::fill(next.begin(), next.end(), 0);
    for (const Record& r : records) ++next[(key(r) >> shift) & mask];
    std::uint32_t sum = 0;
    for (std::uint32_t& c : next) sum += std::exchange(c, sum);
    for (const Record& r : records) buffer[next[(key(r) >> shift) & mask]++] = r;
    records.swap(buffer);
  }
}

struct OutRecord {
  std::uint32_t from, to, id;
  std::uint8_t parity;
  std::int64_t dx, dy;
};
struct InRecord {
  std::uint32_t to, from;
};
}  // namespace

FlatMachine::FlatMachine(const Machine& m) : machine(&m), states(m.state_count()) {
  const auto& ts = m.transitions();
  const std::size_t n = ts.size();
  ensure(n < std::numeric_limits<std::uint32_t>::max() && states < (std::size_t(1) << 30),
         "FlatMachine: more than 2^32 transitions or 2^30 states");
  // One pass over the machine (the only one that follows GMP's limb pointers), in transition
  // order; then the edges sorted by source (and, for the reverse adjacency, by target).
  std::vector<OutRecord> out(n);
  std::vector<InRecord> in(n);
  out_begin.assign(states + 1, 0);
  in_begin.assign(states + 1, 0);
  for (std::size_t t = 0; t < n; ++t) {
    const Transition& tr = ts[t];
    const mpz_srcptr x = tr.dx.get_mpz_t(), y = tr.dy.get_mpz_t();
    OutRecord& r = out[t];
    r.from = static_cast<std::uint32_t>(tr.from);
    r.to = static_cast<std::uint32_t>(tr.to);
    r.id = static_cast<std::uint32_t>(t);
    r.parity = static_cast<std::uint8_t>(mpz_odd_p(x) | (mpz_odd_p(y) << 1));
    small = small && fits_62_bits(tr.dx) && fits_62_bits(tr.dy);
    r.dx = small ? mpz_get_si(x) : 0;
    r.dy = small ? mpz_get_si(y) : 0;
    in[t] = InRecord{r.to, r.from};
    ++out_begin[tr.from + 1];
    ++in_begin[tr.to + 1];
  }
  for (std::size_t q = 0; q < states; ++q) {
    out_begin[q + 1] += out_begin[q];
    in_begin[q + 1] += in_begin[q];
  }
  sort_by_state(out, states, [](const OutRecord& r) { return r.from; });
  sort_by_state(in, states, [](const InRecord& r) { return r.to; });
  to.resize(n);
  id.resize(n);
  parity.resize(n);
  in_from.resize(n);
  if (small) {
    dx.resize(n);
    dy.resize(n);
  }
  for (std::size_t e = 0; e < n; ++e) {
    to[e] = out[e].to;
    id[e] = out[e].id;
    parity[e] = out[e].parity;
    in_from[e] = in[e].from;
  }
  if (small)
    for (std::size_t e = 0; e < n; ++e) {
      dx[e] = out[e].dx;
      dy[e] = out[e].dy;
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
