// `dfslam train DATA... --out DIR`: trains the depth-code network (src/net/trainer.h).
// `dfslam net predict IMAGE [--calib FILE] --out DIR [--raw]`: the network's outputs for one image.
// `dfslam net eval DATASET`: absrel / pc110 of the single-image prediction and of the best code for
// the true depth (how well the code manifold represents depth at all).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "core/error.h"
#include "core/image_ops.h"
#include "core/rectifier.h"
#include "io/atomic_file.h"
#include "io/atomic_folder.h"
#include "io/calibration_file.h"
#include "io/image_file.h"
#include "io/open_sequence.h"
#include "net/depth_net.h"
#include "net/net_eval.h"
#include "net/trainer.h"

namespace df::app {
namespace {
namespace fs = std::filesystem;

/// Float32 .npy (version 1.0), C order.
void write_npy(const std::string& path, const float* data, const std::vector<std::size_t>& shape) {
  std::string dims;
  std::size_t n = 1;
  for (std::size_t s : shape) {
    dims += std::to_string(s) + ", ";
    n *= s;
  }
  if (shape.size() > 1) dims.resize(dims.size() - 1);
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + dims + "), }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string bytes = "\x93NUMPY";
  bytes += '\x01';
  bytes += '\x00';
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>(header.size() >> 8);
  bytes += header;
  bytes.append(reinterpret_cast<const char*>(data), n * sizeof(float));
  write_file_atomic(path, bytes, Overwrite::kYes);
}

/// Linear map of [lo, hi] onto 0..255.
ImageU8 to_u8(const ImageF& img, double lo, double hi) {
  ImageU8 out(img.width(), img.height());
  for (std::size_t k = 0; k < img.size(); ++k) {
    const double v = (img.data()[k] - lo) / std::max(1e-12, hi - lo);
    out.data()[k] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5);
  }
  return out;
}

/// The network input from an image file: rectified with `calib` when given, else the image is
/// taken to have the network camera's field of view (intrinsics scaled to its size).
/// Images whose shape is this far (relative) from the network camera's aspect ratio are refused
/// without a calibration: scaling the intrinsics by the width would put most of the network's
/// view outside the image (a 10000x10 image gives an all-black input).
constexpr double kMaxAspectMismatch = 0.15;
/// Smallest image side, as a fraction of the network camera's: below it the input is mostly
/// interpolation (a 1x1 image is one grey value).
constexpr double kMinSizeFraction = 0.125;

ImageF network_input(const std::string& image, const std::string& calib, const net::NetConfig& c) {
  const ImageF gray = to_gray_float(read_colour_image(image));
  const std::string size = std::to_string(gray.width()) + "x" + std::to_string(gray.height());
  const std::string net_size = std::to_string(c.width) + "x" + std::to_string(c.height);
  if (gray.width() < kMinSizeFraction * c.width || gray.height() < kMinSizeFraction * c.height)
    throw InputError(image, "is " + size + " pixels, too small for the network camera (" + net_size +
                                "); give an image of at least " + std::to_string(int(kMinSizeFraction * c.width)) +
                                "x" + std::to_string(int(kMinSizeFraction * c.height)));
  CameraModel input;
  if (!calib.empty()) {
    input = read_calibration_file(calib);
    if (input.pinhole.width != gray.width() || input.pinhole.height != gray.height())
      throw InputError(image, "is " + size + " pixels but the calibration " + calib + " is for " +
                                  std::to_string(input.pinhole.width) + "x" + std::to_string(input.pinhole.height));
  } else {
    const double aspect = static_cast<double>(gray.width()) / gray.height();
    const double net_aspect = static_cast<double>(c.width) / c.height;
    if (std::abs(aspect / net_aspect - 1) > kMaxAspectMismatch)
      throw InputError(image, "is " + size + " pixels, a shape far from the network camera's " + net_size +
                                  "; without --calib the image is taken to have the network's field of view, which "
                                  "this shape cannot have: pass --calib FILE, or crop it to about " + net_size + "'s shape");
    const double s = static_cast<double>(gray.width()) / c.width;
    input.pinhole = c.camera(0);
    input.pinhole.fx *= s; input.pinhole.fy *= s;
    input.pinhole.cx = (c.cx + 0.5) * s - 0.5;
    input.pinhole.cy = (c.cy + 0.5) * s - 0.5;
    input.pinhole.width = gray.width();
    input.pinhole.height = gray.height();
  }
  if (input.pinhole.width == c.width && input.pinhole.height == c.height && calib.empty()) return gray;
  return Rectifier(input, c.camera(0)).rectify(gray);
}

void predict_command(Context& ctx, const std::string& image, const std::string& calib, const std::string& model,
                     const std::string& out_dir, bool raw, bool force) {
  AtomicFolder folder(out_dir, force ? Overwrite::kYes : Overwrite::kNo);  // checked before the network loads
  const std::string out = folder.str();
  net::NetOptions no = ctx.config.net;
  if (!model.empty()) no.model = model;
  const net::DepthNet dn = net::DepthNet::load(no.model, no);
  const net::NetConfig& c = dn.config();
  const ImageF input = network_input(image, calib, c);
  const net::Prediction p = dn.predict(input);
  const ImageF pred = p.decode(p.code, 0);
  write_png(out + "/input.png", to_u8(input, 0, 1), Overwrite::kYes);
  write_png(out + "/proximity.png", to_u8(pred, 0, 1), Overwrite::kYes);
  write_png(out + "/depth.png", to_u8(dn.to_depth(pred), 0, 4 * c.avg_depth), Overwrite::kYes);  // 0..4a metres
  write_png(out + "/uncertainty.png", to_u8(p.levels[0].log_b, -7, -1), Overwrite::kYes);        // log b
  const int C = c.code_size;
  const net::LevelPrediction& L = p.levels[0];
  for (int i = 0; i < std::min(C, 4); ++i) {
    ImageF col(L.width, L.height);
    double m = 1e-12;
    for (std::size_t k = 0; k < col.size(); ++k) m = std::max(m, std::abs(double(col.data()[k] = L.J[k * C + i])));
    write_png(out + "/jacobian_" + std::to_string(i) + ".png", to_u8(col, -m, m), Overwrite::kYes);
  }
  if (raw) {
    const std::size_t h = L.height, w = L.width;
    write_npy(out + "/p0.npy", L.p0.data(), {h, w});
    write_npy(out + "/J.npy", L.J.data(), {h, w, static_cast<std::size_t>(C)});
    write_npy(out + "/log_b.npy", L.log_b.data(), {h, w});
    write_npy(out + "/code.npy", p.code.data(), {static_cast<std::size_t>(C)});
  }
  folder.commit();
  std::cout << "wrote " << out_dir << " (code size " << C << ", a = " << c.avg_depth << " m)\n";
}

void eval_command(Context& ctx, const std::vector<std::string>& datasets, const std::string& model, double lambda,
                  int max_frames) {
  net::NetOptions no = ctx.config.net;
  if (!model.empty()) no.model = model;
  const net::DepthNet dn = net::DepthNet::load(no.model, no);
  net::NetConfig c = dn.config();
  std::vector<std::string> sets;
  for (const auto& d : datasets)
    for (const auto& e : net::expand_dataset_paths(d)) sets.push_back(e);
  const std::vector<net::TrainingFrame> frames = net::load_training_frames(sets, c, ctx.config.io, max_frames);
  net::NetEvalOptions eo;
  eo.lambda = lambda;
  const net::NetEvalResult r = net::evaluate_net(dn, frames, ctx.config.eval, eo);
  if (r.frames == 0) throw InputError(datasets.front(), "no frame with depth to evaluate");
  std::printf("frames %d (metric scale alignment: %s)\n", r.frames, ctx.config.eval.depth_scale_alignment.c_str());
  std::printf("(a) single-image prediction: absrel %.4f  pc110 %.4f | median-scaled: absrel %.4f  pc110 %.4f  "
              "(mean median scale %.3f)\n",
              r.prediction.absrel, r.prediction.pc110, r.prediction_median.absrel, r.prediction_median.pc110,
              r.prediction_median.scale);
  std::printf("(b) best code for the true depth (lambda %g): absrel %.4f  pc110 %.4f | median-scaled: absrel %.4f  "
              "pc110 %.4f  (mean median scale %.3f)\n",
              lambda, r.code.absrel, r.code.pc110, r.code_median.absrel, r.code_median.pc110, r.code_median.scale);
  std::printf("(c) reference: a constant depth map, median-scaled: absrel %.4f  pc110 %.4f\n", r.constant_median.absrel,
              r.constant_median.pc110);
}

}  // namespace

void register_net_commands(CLI::App& root, Context& ctx) {
  {
    auto* cmd = root.add_subcommand("train", "Train the depth-code network on datasets with depth");
    struct Args {
      std::vector<std::string> data, val, eval;
      std::string out;
      int iterations = -1, seed = -1, batch = -1, max_frames = -1;
      bool force = false;
    };
    auto a = std::make_shared<Args>();
    cmd->add_option("DATA", a->data, "datasets (or folders of datasets, e.g. dfslam synth training output)")->required();
    cmd->add_option("--val", a->val, "held-out datasets (default: every 20th scene of DATA)");
    cmd->add_option("--eval", a->eval,
                    "real datasets with depth scored at every validation (net eval's metrics; best weights kept in OUT/best)");
    cmd->add_option("--out", a->out, "model folder (config.json, weights.pt, checkpoint.pt, training_log.txt)")->required();
    // Explicit bounds: CLI::PositiveNumber would print the largest double as the upper bound.
    cmd->add_option("--iterations", a->iterations, "optimiser steps (default train.iterations)")
        ->check(CLI::Range(1, 100000000));
    cmd->add_option("--seed", a->seed, "seed (default train.seed)")->check(CLI::Range(0, 2147483647));
    cmd->add_option("--batch", a->batch, "batch size (default train.batch_size)")->check(CLI::Range(1, 4096));
    cmd->add_option("--max-frames", a->max_frames, "frames per dataset, 0: all (default train.max_frames_per_dataset)")
        ->check(CLI::Range(0, 100000000));
    cmd->add_flag("--force", a->force, "start over: replace the model folder (at the end, when training finished)");
    cmd->callback([&ctx, a, cmd] {
      net::TrainOptions o = ctx.config.train;
      if (cmd->count("--iterations")) o.iterations = a->iterations;
      if (cmd->count("--seed")) o.seed = a->seed;
      if (cmd->count("--batch")) o.batch_size = a->batch;
      if (cmd->count("--max-frames")) o.max_frames_per_dataset = a->max_frames;
      net::NetConfig c;
      c.width = ctx.config.camera.width;
      c.height = ctx.config.camera.height;
      // The model folder is also the resumable state of a run: a folder with an unfinished
      // checkpoint is continued (that is how an interrupted training goes on); a finished one is
      // refused rather than "resumed" with nothing to do; --force starts over in a temporary
      // folder that replaces the old one only when the new training is complete.
      std::unique_ptr<AtomicFolder> fresh;
      std::string out = a->out;
      if (a->out.empty()) throw UsageError("train: --out: the model folder name is empty");
      if (a->force) {
        fresh = std::make_unique<AtomicFolder>(a->out, Overwrite::kYes);
        out = fresh->str();
      } else if (fs::exists(a->out)) {
        if (!fs::is_directory(a->out)) throw InputError(a->out, "exists and is not a folder");
        const int done = net::checkpoint_iteration(a->out);
        if (done < 0 && !fs::is_empty(a->out))
          throw InputError(a->out, "is not empty and holds no checkpoint.pt of dfslam train; choose a new folder, or "
                                   "pass --force to replace it");
        if (done >= o.iterations)
          throw InputError(a->out, "holds a finished model (" + std::to_string(done) + " iterations, " +
                                       std::to_string(o.iterations) + " asked); nothing to do: pass more --iterations "
                                       "to continue it, or --force to train a new one");
        if (done >= 0)
          std::fprintf(stderr, "dfslam: resuming the training in %s at iteration %d of %d\n", a->out.c_str(), done,
                       o.iterations);
      } else {
        fs::path parent = fs::path(a->out).parent_path();
        std::error_code ec;
        if (!parent.empty()) fs::create_directories(parent, ec);
        if (!parent.empty() && !fs::is_directory(parent))
          throw InputError(a->out, "cannot create its parent folder: " + ec.message());
      }
      const net::TrainStats s = net::train(a->data, a->val, out, c, o, ctx.config.io, a->eval);
      if (fresh) fresh->commit();
      std::printf("iteration %d: loss %.5f recon_l1 %.5f pred_l1 %.5f kl %.3f\n", s.iteration, s.loss, s.recon_l1,
                  s.pred_l1, s.kl);
    });
  }
  auto* net_cmd = root.add_subcommand("net", "The depth-code network");
  net_cmd->require_subcommand(1);
  {
    auto* cmd = net_cmd->add_subcommand("predict", "Predicted depth, uncertainty and Jacobian columns of one image");
    struct Args {
      std::string image, calib, model, out;
      bool raw = false, force = false;
    };
    auto a = std::make_shared<Args>();
    cmd->add_option("IMAGE", a->image, "colour or grayscale image")->required();
    cmd->add_option("--calib", a->calib, "calibration YAML of the image (default: the network camera's field of view)");
    cmd->add_option("--model", a->model, "model folder (default net.model)");
    cmd->add_option("--out", a->out, "output folder")->required();
    cmd->add_flag("--raw", a->raw, "also P0, J (HxWxC), log b and the code at level 0 as float32 .npy");
    cmd->add_flag("--force", a->force, "replace an existing output folder");
    cmd->callback([&ctx, a] { predict_command(ctx, a->image, a->calib, a->model, a->out, a->raw, a->force); });
  }
  {
    auto* cmd = net_cmd->add_subcommand("eval", "absrel/pc110 of the prediction and of the best code for the true depth");
    struct Args {
      std::vector<std::string> data;
      std::string model;
      double lambda = 1e-2;
      int max_frames = 0;
    };
    auto a = std::make_shared<Args>();
    cmd->add_option("DATA", a->data, "datasets with depth")->required();
    cmd->add_option("--model", a->model, "model folder (default net.model)");
    cmd->add_option("--lambda", a->lambda, "code regulariser of the best-code fit");
    cmd->add_option("--max-frames", a->max_frames, "frames per dataset (0: all)")->check(CLI::Range(0, 100000000));
    cmd->callback([&ctx, a] { eval_command(ctx, a->data, a->model, a->lambda, a->max_frames); });
  }
}

}  // namespace df::app
