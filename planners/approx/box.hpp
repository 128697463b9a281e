#pragma once
// Axis-aligned boxes ("bounded hyper-rectangles", §3.3) and the box flag of the CLI.
#include <cstddef>
#include <string>
#include <vector>

namespace footlab::planners::approx {

struct Box {
  std::vector<double> lo, hi;  // lo[i] < hi[i]

  std::size_t dimension() const { return lo.size(); }
  double volume() const;  // Lebesgue measure: the product of the m lengths
  double width(std::size_t i) const { return hi[i] - lo[i]; }
  double centre(std::size_t i) const { return 0.5 * (lo[i] + hi[i]); }
  bool contains(const double* x) const;  // closed box
  // The two halves of the box cut orthogonally to dimension `dim` at its midpoint (§3.3.3).
  // A point with x[dim] >= midpoint belongs to the right half.
  Box left_half(std::size_t dim) const;
  Box right_half(std::size_t dim) const;
};

// "a1,b1,...,am,bm" -> the box [a1,b1] x ... x [am,bm]; InputError naming `flag` otherwise.
Box parse_box(const std::string& text, const std::string& flag);
std::string format_box(const Box& box);  // inverse of parse_box

}  // namespace footlab::planners::approx
