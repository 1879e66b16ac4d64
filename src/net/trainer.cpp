#include "net/trainer.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "core/error.h"
#include "net/depth_net_impl.h"
#include "net/losses.h"
#include "net/net_eval.h"
#include "eval/eval_options.h"
#include <functional>

namespace df::net {
namespace fs = std::filesystem;

namespace {

struct Batch {
  torch::Tensor gray, proximity, mask;
};

using FrameGetter = std::function<TrainingFrame(std::size_t)>;

Batch make_batch(const FrameGetter& frames, const std::vector<std::size_t>& idx, const TrainOptions& o,
                 std::mt19937_64* rng, torch::Device dev) {
  const int n = static_cast<int>(idx.size());
  std::vector<TrainingFrame> loaded;
  for (std::size_t i : idx) loaded.push_back(frames(i));
  const int h = loaded[0].gray.height(), w = loaded[0].gray.width();
  torch::Tensor g = torch::empty({n, 1, h, w}), p = torch::empty({n, 1, h, w});
  for (int b = 0; b < n; ++b) {
    const TrainingFrame f = rng ? augment(loaded[static_cast<std::size_t>(b)], o.augment, *rng) : loaded[static_cast<std::size_t>(b)];
    std::memcpy(g[b].data_ptr<float>(), f.gray.data(), sizeof(float) * f.gray.size());
    std::memcpy(p[b].data_ptr<float>(), f.proximity.data(), sizeof(float) * f.proximity.size());
  }
  torch::Tensor m = ((p > 0) & (p < 1)).to(torch::kFloat);
  return {g.to(dev), p.to(dev), m.to(dev)};
}

struct Losses {
  torch::Tensor total, recon_l1, pred_l1, kl;
};

/// `noise` scales the reparameterisation noise of the encoder's code (0: its mean).
Losses compute_losses(DepthCodeModel& m, const Batch& b, double beta, double pred_weight, double noise) {
  const int L = m->config.levels;
  const ImageFeatures f = m->features->forward(b.gray);
  const LevelTargets t = make_level_targets(b.proximity, b.mask, L);
  auto [mu, logvar] = m->encoder->forward(b.proximity * b.mask, f);
  torch::Tensor code = noise > 0 ? mu + noise * torch::randn_like(mu) * torch::exp(0.5 * logvar) : mu;
  const auto rec = m->decoder->forward(code, f, true);
  auto [pmu, plogvar] = m->predictor->forward(f);
  const auto pred = m->decoder->forward(pmu, f, true);
  Losses out;
  const torch::Tensor nll = laplace_nll(rec, f.log_b, t);
  out.recon_l1 = masked_l1(rec, t);
  out.pred_l1 = masked_l1(pred, t);
  out.kl = kl_to_standard_normal(mu, logvar) + kl_to_standard_normal(pmu, plogvar);
  out.total = nll + pred_weight * out.pred_l1 + beta * out.kl;
  return out;
}

/// Rises linearly from 0 to 1 over the warm-up.
double warmup(const TrainOptions& o, int it) {
  return o.kl_warmup <= 0 ? 1.0 : std::min(1.0, static_cast<double>(it) / o.kl_warmup);
}
double kl_beta(const TrainOptions& o, int it) { return o.kl_weight * warmup(o, it); }
double prediction_weight(const TrainOptions& o, int it) {
  return o.prediction_warmup <= 0 ? o.prediction_weight
                                  : o.prediction_weight * std::min(1.0, static_cast<double>(it) / o.prediction_warmup);
}

TrainStats validate(DepthCodeModel& m, const std::vector<TrainingFrame>& val, const TrainOptions& o, int it,
                    torch::Device dev) {
  TrainStats s;
  s.iteration = it;
  if (val.empty()) return s;
  torch::NoGradGuard ng;
  m->eval();
  int batches = 0;
  for (std::size_t start = 0; start < val.size(); start += o.batch_size) {
    std::vector<std::size_t> idx;
    for (std::size_t k = start; k < std::min(val.size(), start + o.batch_size); ++k) idx.push_back(k);
    const FrameGetter get = [&val](std::size_t i) { return val[i]; };
    const Losses l = compute_losses(m, make_batch(get, idx, o, nullptr, dev), kl_beta(o, it), prediction_weight(o, it), 0.0);
    s.loss += l.total.item<double>();
    s.recon_l1 += l.recon_l1.item<double>();
    s.pred_l1 += l.pred_l1.item<double>();
    s.kl += l.kl.item<double>();
    ++batches;
  }
  m->train();
  s.loss /= batches; s.recon_l1 /= batches; s.pred_l1 /= batches; s.kl /= batches;
  return s;
}

/// avg ← d · avg + (1 − d) · weights for every parameter; buffers are copied.
void blend_weights(DepthCodeModelImpl& avg, DepthCodeModelImpl& weights, double d) {
  torch::NoGradGuard ng;
  const auto ap = avg.parameters(), wp = weights.parameters();
  for (std::size_t i = 0; i < ap.size(); ++i) ap[i].mul_(d).add_(wp[i], 1.0 - d);
  const auto ab = avg.buffers(), wb = weights.buffers();
  for (std::size_t i = 0; i < ab.size(); ++i) ab[i].copy_(wb[i]);
}

std::string format_stats(const char* what, const TrainStats& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s it %d loss %.5f recon_l1 %.5f pred_l1 %.5f kl %.3f", what, s.iteration, s.loss,
                s.recon_l1, s.pred_l1, s.kl);
  return buf;
}

}  // namespace


namespace {
/// The training loop over `n` frames read through `train_frames`; `eval_frames` (real frames,
/// may be empty) are scored with evaluate_net (net_eval.h) at every validation, and the weights
/// with the best prediction on them are kept in out_dir/best.
TrainStats train_loop(std::size_t n, const FrameGetter& train_frames, const std::vector<TrainingFrame>& val_frames,
                      const std::vector<TrainingFrame>& eval_frames, const std::string& out_dir, const NetConfig& config,
                      const TrainOptions& o) {
  if (n == 0) throw InputError("no training frames with depth");
  config.validate("network config");
  fs::create_directories(out_dir);
  torch::set_num_threads(std::max(1, o.threads));
  const torch::Device dev = torch::cuda::is_available() ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
  torch::manual_seed(o.seed);
  DepthCodeModel model(config);
  model->to(dev);
  torch::optim::Adam opt(model->parameters(), torch::optim::AdamOptions(o.learning_rate));
  // The moving average of the weights (TrainOptions::weight_average), a second model on the device.
  DepthCodeModel average{nullptr};
  if (o.weight_average > 0) {
    average = DepthCodeModel(config);
    average->to(dev);
    average->eval();
  }
  int it = 0;
  bool have_average = false;
  const std::string ckpt = out_dir + "/checkpoint.pt";
  std::ofstream log(out_dir + "/training_log.txt", std::ios::app);
  if (fs::exists(ckpt)) {
    try {
      torch::serialize::InputArchive a;
      a.load_from(ckpt, dev);
      model->load(a);
      torch::serialize::InputArchive aa;
      if (average && a.try_read("average", aa)) {
        average->load(aa);
        have_average = true;
      }
      torch::serialize::InputArchive oa;
      a.read("optimizer", oa);
      opt.load(oa);
      torch::Tensor t;
      a.read("iteration", t);
      it = static_cast<int>(t.item<int64_t>());
    } catch (const c10::Error& e) {
      throw InputError(ckpt, std::string("cannot resume from the checkpoint: ") + std::string(e.what()).substr(0, 200));
    }
    log << "resumed at iteration " << it << "\n";
  }
  // A new run, or a checkpoint written before the average was switched on, starts it here.
  if (average && !have_average) blend_weights(*average, *model, 0.0);
  save_net_config(config, out_dir + "/config.json");
  log << "train frames " << n << ", validation frames " << val_frames.size() << ", real evaluation frames "
      << eval_frames.size() << ", batch "
      << o.batch_size << ", lr " << o.learning_rate << ", kl_weight " << o.kl_weight << " (warm-up " << o.kl_warmup
      << "), weight average " << o.weight_average << ", device " << (dev.is_cuda() ? "cuda" : "cpu") << "\n";

  // Seeded data order: epoch e's permutation depends only on (seed, e), so a resumed run sees the
  // same batches as an uninterrupted one.
  const std::size_t bs = static_cast<std::size_t>(std::max(1, o.batch_size));
  // The permutation is drawn once per epoch (not once per sample) and reused until the epoch ends.
  std::size_t perm_epoch = static_cast<std::size_t>(-1);
  std::vector<std::size_t> perm(n);
  auto batch_indices = [&](int step) {
    std::vector<std::size_t> idx;
    for (std::size_t k = 0; k < bs; ++k) {
      const std::size_t pos = static_cast<std::size_t>(step) * bs + k;
      const std::size_t epoch = pos / n;
      if (epoch != perm_epoch) {
        std::iota(perm.begin(), perm.end(), 0);
        std::mt19937_64 r(static_cast<std::uint64_t>(o.seed) * 1000003ULL + epoch);
        std::shuffle(perm.begin(), perm.end(), r);
        perm_epoch = epoch;
      }
      idx.push_back(perm[pos % n]);
    }
    return idx;
  };

  auto save_checkpoint = [&]() {
    torch::serialize::OutputArchive a;
    model->save(a);
    torch::serialize::OutputArchive oa;
    opt.save(oa);
    a.write("optimizer", oa);
    a.write("iteration", torch::tensor(static_cast<int64_t>(it)));
    if (average) {
      torch::serialize::OutputArchive aa;
      average->save(aa);
      a.write("average", aa);
    }
    a.save_to(ckpt + ".tmp");
    fs::rename(ckpt + ".tmp", ckpt);
    DepthCodeModel& saved = average ? average : model;
    saved->to(torch::kCPU);
    save_weights(saved, out_dir + "/weights.pt");
    saved->to(dev);
  };

  // Scores of the saved weights on the real frames; the best prediction's weights go to best/.
  double best_score = 1e30;
  {
    std::ifstream bf(out_dir + "/best/score.txt");
    if (bf) bf >> best_score;
  }
  auto evaluate_real = [&](int at) {
    NetOptions no;
    no.threads = std::max(1, o.threads);
    const DepthNet dn = DepthNet::load(out_dir, no);
    const NetEvalResult r = evaluate_net(dn, eval_frames, EvalOptions{});
    torch::set_num_threads(std::max(1, o.threads));
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "real it %d frames %d pred_absrel %.4f pred_pc110 %.4f median_absrel %.4f median_pc110 %.4f "
                  "median_scale %.3f code_absrel %.4f",
                  at, r.frames, r.prediction.absrel, r.prediction.pc110, r.prediction_median.absrel,
                  r.prediction_median.pc110, r.prediction_median.scale, r.code.absrel);
    log << buf << "\n" << std::flush;
    if (!o.quiet) std::fprintf(stderr, "%s\n", buf);
    const double score = r.prediction.absrel + r.prediction_median.absrel;
    if (r.frames > 0 && score < best_score) {
      best_score = score;
      const std::string best = out_dir + "/best";
      fs::create_directories(best);
      fs::copy_file(out_dir + "/weights.pt", best + "/weights.pt.tmp", fs::copy_options::overwrite_existing);
      fs::rename(best + "/weights.pt.tmp", best + "/weights.pt");
      save_net_config(config, best + "/config.json");
      std::ofstream(best + "/score.txt") << score << "\n" << buf << "\n";
    }
  };

  model->train();
  TrainStats last;
  const auto start = std::chrono::steady_clock::now();
  const int start_it = it;
  double run_loss = 0;
  int run_n = 0;
  while (it < o.iterations) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(o.seed) * 7919ULL + static_cast<std::uint64_t>(it));
    torch::manual_seed(o.seed + 1 + it);  // reparameterisation noise, reproducible after resume
    const double lr = it >= o.lr_decay_start * o.iterations ? o.learning_rate * o.lr_decay_factor : o.learning_rate;
    for (auto& group : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    const Batch b = make_batch(train_frames, batch_indices(it), o, &rng, dev);
    const Losses l = compute_losses(model, b, kl_beta(o, it), prediction_weight(o, it), o.code_noise * warmup(o, it));
    opt.zero_grad();
    l.total.backward();
    opt.step();
    // Early in a run the average follows the weights more closely ((1 + t) / (10 + t), as is usual
    // for Polyak averaging), so that it does not keep the random initialisation.
    if (average) blend_weights(*average, *model, std::min(o.weight_average, (1.0 + it) / (10.0 + it)));
    ++it;
    run_loss += l.total.item<double>();
    ++run_n;
    last.iteration = it;
    last.loss = l.total.item<double>();
    last.recon_l1 = l.recon_l1.item<double>();
    last.pred_l1 = l.pred_l1.item<double>();
    last.kl = l.kl.item<double>();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double speed = (it - start_it) / std::max(1e-9, secs);
    if (!o.quiet) {
      const int bar = 30, done = static_cast<int>(bar * static_cast<double>(it) / o.iterations);
      std::fprintf(stderr, "\r[%s%s] %d/%d loss %.4f recon %.4f pred %.4f  %.2f it/s  ", std::string(done, '#').c_str(),
                   std::string(bar - done, '.').c_str(), it, o.iterations, last.loss, last.recon_l1, last.pred_l1, speed);
    }
    if (it % 20 == 0 || it == o.iterations) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "it %d mean_loss %.5f recon_l1 %.5f pred_l1 %.5f kl %.3f beta %.2e %.2f it/s", it,
                    run_loss / run_n, last.recon_l1, last.pred_l1, last.kl, kl_beta(o, it), speed);
      log << buf << "\n" << std::flush;
      run_loss = 0;
      run_n = 0;
    }
    if (o.validate_every > 0 && (it % o.validate_every == 0 || it == o.iterations) && !val_frames.empty()) {
      const TrainStats v = validate(average ? average : model, val_frames, o, it, dev);
      log << format_stats("validation", v) << "\n" << std::flush;
      if (!o.quiet) std::fprintf(stderr, "\n%s\n", format_stats("validation", v).c_str());
      last = v;
    }
    const bool validated = o.validate_every > 0 && (it % o.validate_every == 0 || it == o.iterations);
    if (it % std::max(1, o.checkpoint_every) == 0 || it == o.iterations || (validated && !eval_frames.empty()))
      save_checkpoint();
    if (validated && !eval_frames.empty()) evaluate_real(it);
  }
  if (!o.quiet) std::fprintf(stderr, "\n");
  if (it == start_it) save_checkpoint();
  return last;
}

}  // namespace

TrainStats train_on_frames(std::vector<TrainingFrame> train_frames, std::vector<TrainingFrame> val_frames,
                           const std::string& out_dir, const NetConfig& config, const TrainOptions& o) {
  const FrameGetter get = [&train_frames](std::size_t i) { return train_frames[i]; };
  return train_loop(train_frames.size(), get, val_frames, {}, out_dir, config, o);
}

int checkpoint_iteration(const std::string& out_dir) {
  const std::string ckpt = out_dir + "/checkpoint.pt";
  if (!fs::exists(ckpt)) return -1;
  try {
    torch::serialize::InputArchive a;
    a.load_from(ckpt, torch::Device(torch::kCPU));
    torch::Tensor t;
    a.read("iteration", t);
    return static_cast<int>(t.item<int64_t>());
  } catch (const c10::Error& e) {
    throw InputError(ckpt, std::string("cannot read the checkpoint: ") + std::string(e.what()).substr(0, 200));
  }
}

TrainStats train(const std::vector<std::string>& train_paths, const std::vector<std::string>& val_paths,
                 const std::string& out_dir, NetConfig config, const TrainOptions& o, const IoOptions& io,
                 const std::vector<std::string>& eval_paths) {
  std::vector<std::string> train_sets, val_sets, eval_sets;
  for (const auto& p : train_paths)
    for (const auto& e : expand_dataset_paths(p)) train_sets.push_back(e);
  for (const auto& p : val_paths)
    for (const auto& e : expand_dataset_paths(p)) val_sets.push_back(e);
  for (const auto& p : eval_paths)
    for (const auto& e : expand_dataset_paths(p)) eval_sets.push_back(e);
  // A resumed run must rectify onto the intrinsics it started with.
  if (fs::exists(out_dir + "/config.json")) config = load_net_config(out_dir + "/config.json");
  // Indexed first, read from disk per batch when too many to hold in memory.
  FrameIndex index(train_sets, config, io, o.max_frames_per_dataset);
  std::vector<TrainingFrame> val_frames, eval_frames;
  if (!val_sets.empty()) val_frames = load_training_frames(val_sets, config, io, o.max_frames_per_dataset, 1000000);
  if (!eval_sets.empty()) {
    NetConfig c = config;
    eval_frames = load_training_frames(eval_sets, c, io, 0, 2000000);
  }
  if (val_sets.empty()) {
    // Hold out whole scenes (every k-th dataset), never frames of a scene seen in training.
    const int k = std::max(2, static_cast<int>(1.0 / std::max(1e-6, o.validation_fraction)));
    const FrameIndex held = index.subset([&](std::size_t i) { return index.scene(static_cast<std::size_t>(i)) % k == k - 1; });
    index = index.subset([&](std::size_t i) { return index.scene(i) % k != k - 1; });
    for (std::size_t i = 0; i < held.size() && static_cast<int>(i) < o.max_validation_frames; ++i)
      val_frames.push_back(held.load(i * std::max<std::size_t>(1, held.size() / std::max(1, o.max_validation_frames))));
  }
  if (static_cast<int>(index.size()) <= o.in_memory_frames) {
    std::vector<TrainingFrame> frames;
    frames.reserve(index.size());
    for (std::size_t i = 0; i < index.size(); ++i) frames.push_back(index.load(i));
    const FrameGetter get = [&frames](std::size_t i) { return frames[i]; };
    return train_loop(frames.size(), get, val_frames, eval_frames, out_dir, config, o);
  }
  const FrameGetter get = [&index](std::size_t i) { return index.load(i); };
  return train_loop(index.size(), get, val_frames, eval_frames, out_dir, config, o);
}

}  // namespace df::net
