#include "net/net_eval.h"

#include "eval/depth_metrics.h"
#include "net/code_fit.h"

namespace df::net {
namespace {

void add_score(DepthScore& sum, const DepthMetrics& m) {
  sum.absrel += m.absrel;
  sum.pc110 += m.pc110;
  sum.scale += m.scale;
}

DepthScore mean(DepthScore s, int n) {
  if (n == 0) return {};
  s.absrel /= n; s.pc110 /= n; s.scale /= n;
  return s;
}

}  // namespace

NetEvalAccumulator::NetEvalAccumulator(const EvalOptions& eval) : eval_(eval) {
  for (DepthScore* s : {&sum_.prediction, &sum_.prediction_median, &sum_.code, &sum_.code_median, &sum_.constant_median})
    s->scale = 0;
}

bool NetEvalAccumulator::add(const ImageF& truth, const ImageF& prediction, const ImageF& best_code) {
  EvalOptions median = eval_;
  median.depth_scale_alignment = "median";
  const DepthMetrics pa = compute_depth_metrics(truth, prediction, eval_);
  const DepthMetrics ba = compute_depth_metrics(truth, best_code, eval_);
  if (pa.pixels == 0 || ba.pixels == 0) return false;
  const DepthMetrics pm = compute_depth_metrics(truth, prediction, median);
  const DepthMetrics bm = compute_depth_metrics(truth, best_code, median);
  add_score(sum_.prediction, pa);
  add_score(sum_.code, ba);
  add_score(sum_.prediction_median, pm);
  add_score(sum_.code_median, bm);
  add_score(sum_.constant_median, compute_depth_metrics(truth, ImageF(truth.width(), truth.height(), 1.f), median));
  ++sum_.frames;
  return true;
}

NetEvalResult NetEvalAccumulator::finish() const {
  NetEvalResult r;
  r.frames = sum_.frames;
  r.prediction = mean(sum_.prediction, r.frames);
  r.prediction_median = mean(sum_.prediction_median, r.frames);
  r.code = mean(sum_.code, r.frames);
  r.code_median = mean(sum_.code_median, r.frames);
  r.constant_median = mean(sum_.constant_median, r.frames);
  return r;
}

NetEvalResult evaluate_net(const DepthNet& net, const std::vector<TrainingFrame>& frames, const EvalOptions& eval,
                           const NetEvalOptions& options) {
  NetEvalAccumulator acc(eval);
  const NetConfig& c = net.config();
  for (const TrainingFrame& f : frames) {
    const Prediction p = net.predict(f.gray);
    ImageF truth(f.proximity.width(), f.proximity.height(), 0.f);
    for (std::size_t k = 0; k < truth.size(); ++k) truth.data()[k] = static_cast<float>(c.to_depth(f.proximity.data()[k]));
    const Eigen::VectorXf best = fit_code(p, f.proximity, 0, options.lambda);
    acc.add(truth, net.to_depth(p.decode(p.code, 0)), net.to_depth(p.decode(best, 0)));
  }
  return acc.finish();
}

}  // namespace df::net
