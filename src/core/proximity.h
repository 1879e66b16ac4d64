#pragma once
// Proximity p = a / (a + d) and depth d [m] (DESIGN.md section 3). `a` is the network's average
// depth [m], read from its config by the caller; nothing here assumes a value. A proximity outside
// (0, 1) has no valid depth.
namespace df {

template <typename S>
inline bool valid_proximity(S p) {
  return p > S(0) && p < S(1);
}
/// d = a (1 − p) / p [m]; only meaningful for a valid p.
template <typename S>
inline S proximity_to_depth(S p, S a) {
  return a * (S(1) - p) / p;
}
/// ∂d/∂p = −a / p².
template <typename S>
inline S depth_derivative(S p, S a) {
  return -a / (p * p);
}
/// p = a / (a + d) for a depth d ≥ 0 [m].
template <typename S>
inline S depth_to_proximity(S d, S a) {
  return a / (a + d);
}

}  // namespace df
