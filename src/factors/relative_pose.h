#pragma once
// A residual that depends on two poses only through T_ji = T_j⁻¹·T_i: perturbing T_j on the right,
//   Exp(−ξ_j)·T_ji = T_ji·Exp(−Adj(T_ij)·ξ_j),
// so ∂r/∂ξ_j = −∂r/∂ξ_i · Adj(T_ij). The dense factors therefore accumulate their system over the
// other keys only (38 instead of 44 columns per pixel for code size 32: ~25% fewer flops) and
// expand it here, exactly: with full = M·reduced, H = M H' Mᵀ and g = M g'.
#include <Eigen/Core>
#include <vector>

#include "core/se3.h"

namespace df {

/// The map M (full_dim × reduced_dim) from the reduced tangent (without ξ_j) to the full one:
/// reduced column c goes to full column `reduced_to_full[c]`; ξ_j, at full columns
/// [pose_j, pose_j + 6), is −Adj(T_ij)ᵀ times ξ_i at reduced columns [pose_i, pose_i + 6).
inline Eigen::MatrixXd relative_pose_expansion(const SE3d& T_ij, int full_dim, const std::vector<int>& reduced_to_full,
                                               int pose_i, int pose_j) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(full_dim, int(reduced_to_full.size()));
  for (std::size_t c = 0; c < reduced_to_full.size(); ++c) M(reduced_to_full[c], int(c)) = 1;
  M.block<6, 6>(pose_j, pose_i) = -T_ij.adjoint().transpose();
  return M;
}

}  // namespace df
