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

namespace df::net {
namespace fs = std::filesystem;

namespace {

struct Batch {
  torch::Tensor gray, proximity, mask;
};

Batch make_batch(const std::vector<TrainingFrame>& frames, const std::vector<std::size_t>& idx,
                 const TrainOptions& o, std::mt19937_64* rng, torch::Device dev) {
  const int n = static_cast<int>(idx.size());
  const int h = frames[idx[0]].gray.height(), w = frames[idx[0]].gray.width();
  torch::Tensor g = torch::empty({n, 1, h, w}), p = torch::empty({n, 1, h, w});
  for (int b = 0; b < n; ++b) {
    const TrainingFrame f = rng ? augment(frames[idx[b]], o.augment, *rng) : frames[idx[b]];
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
    const Losses l = compute_losses(m, make_batch(val, idx, o, nullptr, dev), kl_beta(o, it), prediction_weight(o, it), 0.0);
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

std::string format_stats(const char* what, const TrainStats& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s it %d loss %.5f recon_l1 %.5f pred_l1 %.5f kl %.3f", what, s.iteration, s.loss,
                s.recon_l1, s.pred_l1, s.kl);
  return buf;
}

}  // namespace

TrainStats train_on_frames(std::vector<TrainingFrame> train_frames, std::vector<TrainingFrame> val_frames,
                           const std::string& out_dir, const NetConfig& config, const TrainOptions& o) {
  if (train_frames.empty()) throw InputError("no training frames with depth");
  config.validate("network config");
  fs::create_directories(out_dir);
  torch::set_num_threads(std::max(1, o.threads));
  const torch::Device dev = torch::cuda::is_available() ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
  torch::manual_seed(o.seed);
  DepthCodeModel model(config);
  model->to(dev);
  torch::optim::Adam opt(model->parameters(), torch::optim::AdamOptions(o.learning_rate));
  int it = 0;
  const std::string ckpt = out_dir + "/checkpoint.pt";
  std::ofstream log(out_dir + "/training_log.txt", std::ios::app);
  if (fs::exists(ckpt)) {
    try {
      torch::serialize::InputArchive a;
      a.load_from(ckpt, dev);
      model->load(a);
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
  save_net_config(config, out_dir + "/config.json");
  log << "train frames " << train_frames.size() << ", validation frames " << val_frames.size() << ", batch "
      << o.batch_size << ", lr " << o.learning_rate << ", kl_weight " << o.kl_weight << " (warm-up " << o.kl_warmup
      << "), device " << (dev.is_cuda() ? "cuda" : "cpu") << "\n";

  // Seeded data order: epoch e's permutation depends only on (seed, e), so a resumed run sees the
  // same batches as an uninterrupted one.
  const std::size_t n = train_frames.size();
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
    a.save_to(ckpt + ".tmp");
    fs::rename(ckpt + ".tmp", ckpt);
    model->to(torch::kCPU);
    save_weights(model, out_dir + "/weights.pt");
    model->to(dev);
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
      const TrainStats v = validate(model, val_frames, o, it, dev);
      log << format_stats("validation", v) << "\n" << std::flush;
      if (!o.quiet) std::fprintf(stderr, "\n%s\n", format_stats("validation", v).c_str());
      last = v;
    }
    if (it % std::max(1, o.checkpoint_every) == 0 || it == o.iterations) save_checkpoint();
  }
  if (!o.quiet) std::fprintf(stderr, "\n");
  if (it == start_it) save_checkpoint();
  return last;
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
                 const std::string& out_dir, NetConfig config, const TrainOptions& o, const IoOptions& io) {
  std::vector<std::string> train_sets, val_sets;
  for (const auto& p : train_paths)
    for (const auto& e : expand_dataset_paths(p)) train_sets.push_back(e);
  for (const auto& p : val_paths)
    for (const auto& e : expand_dataset_paths(p)) val_sets.push_back(e);
  // A resumed run must rectify onto the intrinsics it started with.
  if (fs::exists(out_dir + "/config.json")) config = load_net_config(out_dir + "/config.json");
  std::vector<TrainingFrame> train_frames = load_training_frames(train_sets, config, io, o.max_frames_per_dataset);
  std::vector<TrainingFrame> val_frames;
  if (!val_sets.empty()) {
    val_frames = load_training_frames(val_sets, config, io, o.max_frames_per_dataset, 1000000);
  } else {
    // Hold out whole scenes (every k-th dataset), never frames of a scene seen in training.
    const int k = std::max(2, static_cast<int>(1.0 / std::max(1e-6, o.validation_fraction)));
    std::vector<TrainingFrame> keep;
    for (auto& f : train_frames) (f.scene % k == k - 1 ? val_frames : keep).push_back(std::move(f));
    train_frames = std::move(keep);
  }
  return train_on_frames(std::move(train_frames), std::move(val_frames), out_dir, config, o);
}

}  // namespace df::net
