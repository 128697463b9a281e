#pragma once
// Plain double vectors for the floating-point side of the planners (searches, sampling);
// every answer they produce is re-checked with exact rationals before it is reported.
#include <cmath>

namespace footlab::geometry {

struct Vec2 {
  double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }
inline Vec2 normalized(Vec2 a) {
  double n = norm(a);
  return n > 0 ? Vec2{a.x / n, a.y / n} : Vec2{0, 0};
}
inline Vec2 perp_left(Vec2 a) { return {-a.y, a.x}; }
// a turned by the angle whose (cos, sin) is the unit vector `dir` (no trigonometry).
inline Vec2 rotate(Vec2 a, Vec2 dir) { return {dir.x * a.x - dir.y * a.y, dir.y * a.x + dir.x * a.y}; }
inline Vec2 rotate(Vec2 a, double angle) { return rotate(a, Vec2{std::cos(angle), std::sin(angle)}); }

}  // namespace footlab::geometry
