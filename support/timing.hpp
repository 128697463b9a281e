#pragma once
// Timings that a claim's verdict compares with each other: measured in interleaved rounds of
// thread CPU time (other processes of a shared machine do not add to it, and a slow spell falls
// on every contender alike), and read with a tolerance: two timings within 10 % of each other are
// a tie, not an order.
#include <functional>
#include <vector>

namespace footlab::support {

// Runs contenders[0], contenders[1], ... once each per round, for `rounds` rounds, and returns,
// for each contender, the smallest thread CPU time (s) of its rounds.
std::vector<double> interleaved_cpu_seconds(std::size_t rounds, const std::vector<std::function<void()>>& contenders);

inline constexpr double kTimingTie = 0.10;
enum class TimingOrder { faster, tie, slower };
// a against b: a tie when the larger is at most (1 + tie) times the smaller.
TimingOrder compare_timings(double a, double b, double tie = kTimingTie);
// a is faster than b or ties with it.
inline bool not_slower(double a, double b, double tie = kTimingTie) { return compare_timings(a, b, tie) != TimingOrder::slower; }
const char* to_string(TimingOrder order);

}  // namespace footlab::support
