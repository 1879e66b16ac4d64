#pragma once
// The warp shared by the factors: a pixel x of keyframe i with proximity p goes to
//   P = π_i⁻¹(x, d) = ray(x)·d,  d = a(1 − p)/p,   q = T_ji·P,   x̂ = π_j(q),
// and, for a residual r with row gradient ∂r/∂q, its derivatives by the right perturbations of
// T_i, T_j (T ⊕ ξ = T·Exp(ξ)) and the code of i:
//   ∂q/∂ξ_i = R_ji [I | −[P]×]          → (u, P × u) with u = R_jiᵀ (∂r/∂q)ᵀ
//   ∂q/∂ξ_j = [−I | [q]×]                → (−∂r/∂q, ∂r/∂q × q)
//   ∂q/∂c_i = R_ji ray · (−a/p²) · J_i(x) → (u·ray)(−a/p²) J_i(x)
// Templated on the scalar: float when linearising, double for error().
#include <Eigen/Core>

#include "core/pinhole_camera.h"
#include "core/se3.h"
#include "core/proximity.h"

namespace df {

template <typename S>
struct DepthWarp {
  using V3 = Eigen::Matrix<S, 3, 1>;
  using M3 = Eigen::Matrix<S, 3, 3>;

  struct Point {
    S p = 0;         ///< proximity at x
    V3 ray, P, q;    ///< ray (z = 1) and point in i [m], point in j [m]
    S u = 0, v = 0;  ///< pixel in j
  };

  M3 R;
  V3 t;
  S fxi, fyi, cxi, cyi, fxj, fyj, cxj, cyj;
  S a;

  DepthWarp(const SE3d& T_ji, const PinholeCamera& ci, const PinholeCamera& cj, double avg_depth)
      : R(T_ji.rotation().cast<S>()),
        t(T_ji.translation().cast<S>()),
        fxi(S(ci.fx)),
        fyi(S(ci.fy)),
        cxi(S(ci.cx)),
        cyi(S(ci.cy)),
        fxj(S(cj.fx)),
        fyj(S(cj.fy)),
        cxj(S(cj.cx)),
        cyj(S(cj.cy)),
        a(S(avg_depth)) {}

  /// Warps (x, y) of i with proximity p; false where p is invalid or q is not in front of j.
  bool warp(S x, S y, S p, Point* pt) const {
    if (!valid_proximity(p)) return false;
    pt->p = p;
    const S d = proximity_to_depth(p, a);
    pt->ray = V3((x - cxi) / fxi, (y - cyi) / fyi, S(1));
    pt->P = pt->ray * d;
    pt->q = R * pt->P + t;
    if (!(pt->q.z() > S(0))) return false;
    const S iz = S(1) / pt->q.z();
    pt->u = fxj * pt->q.x() * iz + cxj;
    pt->v = fyj * pt->q.y() * iz + cyj;
    return true;
  }

  /// ∂r/∂q of a residual that depends on x̂ only through the row gradient (gu, gv) = ∂r/∂x̂.
  V3 through_projection(const Point& pt, S gu, S gv) const {
    const S iz = S(1) / pt.q.z();
    const S a_u = gu * fxj * iz, a_v = gv * fyj * iz;
    return V3(a_u, a_v, -(a_u * pt.q.x() + a_v * pt.q.y()) * iz);
  }

  /// Writes scale·∂r/∂δ for T_i (6), c_i (code_size) and, unless `pose_j` is null, T_j (6), given
  /// gq = ∂r/∂q and i's code Jacobian row `J` (∂p/∂c at x). The dense factors leave T_j out: r
  /// depends on the poses through T_ji only, so ∂r/∂ξ_j = −∂r/∂ξ_i · Adj(T_ij) (relative_pose.h).
  void write_jacobian(const Point& pt, const V3& gq, const float* J, int code_size, S scale, S* pose_i, S* code_i,
                      S* pose_j) const {
    const V3 u = R.transpose() * gq;
    const V3 w = pt.P.cross(u);
    for (int k = 0; k < 3; ++k) {
      pose_i[k] = scale * u[k];
      pose_i[3 + k] = scale * w[k];
    }
    const S c = scale * u.dot(pt.ray) * depth_derivative(pt.p, a);
    for (int k = 0; k < code_size; ++k) code_i[k] = c * S(J[k]);
    if (pose_j == nullptr) return;
    const V3 wj = gq.cross(pt.q);
    for (int k = 0; k < 3; ++k) {
      pose_j[k] = -scale * gq[k];
      pose_j[3 + k] = scale * wj[k];
    }
  }
};

/// p0 + J·code at one pixel (J: code_size floats; code an Eigen vector of S).
template <typename S, typename Code>
inline S decode_proximity(float p0, const float* J, const Code& code, int code_size) {
  return S(p0) + Eigen::Map<const Eigen::VectorXf>(J, code_size).template cast<S>().dot(code);
}

}  // namespace df
