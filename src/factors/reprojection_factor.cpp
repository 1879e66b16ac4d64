#include "factors/reprojection_factor.h"

#include <cmath>
#include <stdexcept>

#include "core/robust_kernel.h"
#include "core/interpolation.h"
#include "factors/depth_warp.h"

namespace df {

ReprojectionFactor::ReprojectionFactor(Key pose_i, Key code_i, Key pose_j, std::shared_ptr<const Keyframe> i,
                                       const PinholeCamera& camera_j, const std::vector<Correspondence>& matches,
                                       const ReprojectionOptions& options)
    : Factor({pose_i, code_i, pose_j}), i_(std::move(i)), camera_j_(camera_j), options_(options) {
  if (!i_ || !i_->has_depth()) throw std::invalid_argument("ReprojectionFactor: keyframe i needs depth");
  const KeyframeLevel& l = i_->level(0);
  const int C = i_->code_size();
  for (const Correspondence& c : matches) {
    if (!in_interpolation_domain(l.width(), l.height(), c.x_i.x(), c.x_i.y()) || !(c.weight >= 0)) continue;
    // The proximity at a fixed sub-pixel x_i is affine in the code: p̄ = Σ w_k p0_k + (Σ w_k J_k)·c.
    const BilinearStencil<double> st(l.width(), l.height(), c.x_i.x(), c.x_i.y());
    const Eigen::Vector4d w = st.weights();
    const int idx[4] = {st.y0 * l.width() + st.x0, st.y0 * l.width() + st.x0 + 1, (st.y0 + 1) * l.width() + st.x0,
                        (st.y0 + 1) * l.width() + st.x0 + 1};
    Match m{c, 0.f, int(jacobians_.size())};
    jacobians_.resize(jacobians_.size() + C, 0.f);
    double p0 = 0;
    for (int k = 0; k < 4; ++k) {
      p0 += w[k] * l.p0.data()[idx[k]];
      const float* J = l.jacobian(idx[k], C);
      for (int q = 0; q < C; ++q) jacobians_[m.j0 + q] += float(w[k] * J[q]);
    }
    m.p0 = float(p0);
    matches_.push_back(m);
  }
}

bool ReprojectionFactor::residual(const Values& values, const Match& m, Eigen::Vector2d* r,
                                  Eigen::Matrix<double, 2, Eigen::Dynamic>* J) const {
  const int C = i_->code_size();
  if (values.vector(keys()[1]).size() != C)
    throw std::invalid_argument("ReprojectionFactor: code variable size differs from the keyframe's");
  const DepthWarp<double> warp(values.pose(keys()[2]).inverse() * values.pose(keys()[0]), i_->level(0).camera,
                               camera_j_, i_->avg_depth());
  const double p = decode_proximity<double>(m.p0, jacobians_.data() + m.j0, values.vector(keys()[1]), C);
  DepthWarp<double>::Point pt;
  if (!warp.warp(m.c.x_i.x(), m.c.x_i.y(), p, &pt)) return false;
  *r = Eigen::Vector2d(pt.u, pt.v) - m.c.x_j;
  if (J != nullptr) {
    J->resize(2, 12 + C);
    for (int row = 0; row < 2; ++row) {
      const Eigen::Vector3d gq = warp.through_projection(pt, row == 0 ? 1.0 : 0.0, row == 0 ? 0.0 : 1.0);
      Eigen::VectorXd a(12 + C);
      warp.write_jacobian(pt, gq, jacobians_.data() + m.j0, C, 1.0, a.data(), a.data() + 6, a.data() + 6 + C);
      J->row(row) = a.transpose();
    }
  }
  return true;
}

LinearFactor ReprojectionFactor::linearize(const Values& values) const {
  LinearFactor lf = zero_linear_factor(values);
  const CauchyKernel cauchy{options_.cauchy_scale};
  const double inv_var = 1.0 / (options_.sigma * options_.sigma);
  Eigen::Matrix<double, 2, Eigen::Dynamic> J;
  for (const Match& m : matches_) {
    Eigen::Vector2d r;
    if (!residual(values, m, &r, &J)) continue;
    const double s = r.norm();
    lf.error += m.c.weight * inv_var * cauchy.loss(s);
    const double w = m.c.weight * inv_var * cauchy.weight(s);
    lf.H.selfadjointView<Eigen::Lower>().rankUpdate(J.transpose(), w);
    lf.g.noalias() += w * J.transpose() * r;
  }
  lf.H = lf.H.selfadjointView<Eigen::Lower>();
  return lf;
}

double ReprojectionFactor::error(const Values& values) const {
  const CauchyKernel cauchy{options_.cauchy_scale};
  const double inv_var = 1.0 / (options_.sigma * options_.sigma);
  double e = 0;
  for (const Match& m : matches_) {
    Eigen::Vector2d r;
    if (residual(values, m, &r, nullptr)) e += m.c.weight * inv_var * cauchy.loss(r.norm());
  }
  return e;
}

Eigen::VectorXd ReprojectionFactor::whitened_residuals(const Values& values) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(2 * num_matches());
  for (int k = 0; k < num_matches(); ++k) {
    Eigen::Vector2d r;
    if (residual(values, matches_[k], &r, nullptr))
      out.segment<2>(2 * k) = std::sqrt(matches_[k].c.weight) * r / options_.sigma;
  }
  return out;
}

}  // namespace df
