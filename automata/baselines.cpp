#include "automata/baselines.hpp"

#include "support/error.hpp"

namespace footlab::automata {

long scan_weights(const Machine& m) {
  long parity = 0;
  for (const Transition& t : m.transitions()) parity += mpz_odd_p(t.dx.get_mpz_t()) + mpz_odd_p(t.dy.get_mpz_t());
  return parity;
}

SearchFloor::Result SearchFloor::run(const Machine& m, StateId q0) {
  const std::size_t n = m.state_count(), edge_count = m.transition_count();
  ensure(q0 < n, "SearchFloor: q0 is not a state");
  ensure(n < (std::size_t(1) << 31) && edge_count < (std::size_t(1) << 32), "SearchFloor: machine too large");
  // Counting sort by source: degrees, their prefix sums, then every edge at its row's next slot.
  row_start_.assign(n + 1, 0);
  for (const Transition& t : m.transitions()) ++row_start_[t.from + 1];
  for (std::size_t q = 0; q < n; ++q) row_start_[q + 1] += row_start_[q];
  edges_.resize(edge_count);
  for (const Transition& t : m.transitions())
    edges_[row_start_[t.from]++] = static_cast<std::uint32_t>(t.to) << 1 | (mpz_odd_p(t.dx.get_mpz_t()) ? 1u : 0u);
  // The placement moved every row start to the next row's: shift them back.
  for (std::size_t q = n; q > 0; --q) row_start_[q] = row_start_[q - 1];
  row_start_[0] = 0;
  // Breadth-first search from q0, a bit per state.
  seen_.assign((n + 63) / 64, 0);
  queue_.clear();
  queue_.push_back(static_cast<std::uint32_t>(q0));
  seen_[q0 / 64] |= std::uint64_t(1) << (q0 % 64);
  Result result;
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const std::uint32_t q = queue_[head];
    for (std::uint32_t i = row_start_[q]; i < row_start_[q + 1]; ++i) {
      const std::uint32_t next = edges_[i] >> 1;
      result.odd_edges += edges_[i] & 1u;
      const std::uint64_t bit = std::uint64_t(1) << (next % 64);
      if (seen_[next / 64] & bit) continue;
      seen_[next / 64] |= bit;
      queue_.push_back(next);
    }
  }
  result.reached = queue_.size();
  return result;
}

}  // namespace footlab::automata
