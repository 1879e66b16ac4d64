#include "net/depth_net.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "core/error.h"
#include "net/depth_net_impl.h"

#ifndef DFSLAM_MODEL_DIR
#define DFSLAM_MODEL_DIR "models"
#endif

namespace df::net {
namespace fs = std::filesystem;

std::string default_model_path() { return std::string(DFSLAM_MODEL_DIR) + "/default"; }

void save_weights(DepthCodeModel& model, const std::string& path) {
  const std::string tmp = path + ".tmp";
  torch::save(model, tmp);
  fs::rename(tmp, path);
}

void load_weights(DepthCodeModel& model, const std::string& path) {
  if (!fs::exists(path)) throw InputError(path, "weights file not found");
  // torch::load replaces tensors whatever their shape, so the architecture is checked here.
  std::vector<std::pair<std::string, std::vector<int64_t>>> expected;
  for (const auto& kv : model->named_parameters()) expected.emplace_back(kv.key(), kv.value().sizes().vec());
  try {
    torch::load(model, path);
    std::size_t i = 0;
    for (const auto& kv : model->named_parameters()) {
      if (i >= expected.size() || kv.value().sizes().vec() != expected[i].second)
        throw InputError(path, "the weights are of another architecture than config.json (parameter " + kv.key() +
                                   " has shape " + c10::str(kv.value().sizes()) + ")");
      ++i;
    }
  } catch (const c10::Error& e) {
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    throw InputError(path, "cannot load the weights (truncated file or another architecture than config.json): " + what);
  }
}

torch::Tensor image_to_tensor(const ImageF& img, const NetConfig& c) {
  if (img.width() != c.width || img.height() != c.height)
    throw InputError("network input is " + std::to_string(img.width()) + "x" + std::to_string(img.height()) +
                     ", the network takes " + std::to_string(c.width) + "x" + std::to_string(c.height));
  return torch::from_blob(const_cast<float*>(img.data()), {1, 1, img.height(), img.width()}, torch::kFloat).clone();
}

ImageF tensor_to_image(const torch::Tensor& t) {
  torch::Tensor c = t.to(torch::kCPU).to(torch::kFloat).contiguous();
  const int h = static_cast<int>(c.size(-2)), w = static_cast<int>(c.size(-1));
  ImageF img(w, h);
  std::memcpy(img.data(), c.data_ptr<float>(), sizeof(float) * img.size());
  return img;
}

ImageF Prediction::decode(const Eigen::VectorXf& code, int level) const {
  const LevelPrediction& L = levels.at(level);
  const int n = static_cast<int>(code.size());
  ImageF out = L.p0;
  Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
      L.J.data(), static_cast<Eigen::Index>(L.p0.size()), n);
  Eigen::Map<Eigen::VectorXf>(out.data(), static_cast<Eigen::Index>(out.size())) += J * code;
  return out;
}

DepthNet::DepthNet(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DepthNet::~DepthNet() = default;
DepthNet::DepthNet(DepthNet&&) noexcept = default;
DepthNet& DepthNet::operator=(DepthNet&&) noexcept = default;
const NetConfig& DepthNet::config() const { return impl_->config; }

void set_torch_threads(int threads) { torch::set_num_threads(std::max(1, threads)); }

DepthNet DepthNet::create(const NetConfig& config, std::uint64_t seed, const NetOptions& options) {
  config.validate("network config");
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  {
    // Seeded initialisation without changing the process's random state: the default generator's
    // state is put back afterwards (the thread count is the program's, set_torch_threads).
    // (The generator's mutex is taken per call: the model's initialisers draw from it too.)
    at::Generator gen = at::detail::getDefaultCPUGenerator();
    at::Tensor state;
    {
      std::lock_guard<std::mutex> lock(gen.mutex());
      state = gen.get_state();
      gen.set_current_seed(seed);
    }
    impl->model = DepthCodeModel(config);
    std::lock_guard<std::mutex> lock(gen.mutex());
    gen.set_state(state);
  }
  impl->threads = std::max(1, options.threads);
  impl->model->eval();
  return DepthNet(std::move(impl));
}

DepthNet DepthNet::load(const std::string& folder, const NetOptions& options) {
  const std::string dir = folder.empty() ? default_model_path() : folder;
  const NetConfig config = load_net_config(dir + "/config.json");
  DepthNet net = create(config, 0, options);
  load_weights(net.impl_->model, dir + "/weights.pt");
  net.impl_->model->eval();
  return net;
}

void DepthNet::save(const std::string& folder) const {
  fs::create_directories(folder);
  save_net_config(impl_->config, folder + "/config.json");
  save_weights(impl_->model, folder + "/weights.pt");
}

ImageF DepthNet::to_depth(const ImageF& p) const {
  ImageF d(p.width(), p.height(), 0.f);
  for (std::size_t k = 0; k < p.size(); ++k) d.data()[k] = static_cast<float>(impl_->config.to_depth(p.data()[k]));
  return d;
}

Prediction DepthNet::predict(const ImageF& gray, PredictTiming* timing) const {
  using clock = std::chrono::steady_clock;
  auto ms = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  c10::InferenceMode guard;
  DepthCodeModel& m = impl_->model;
  const NetConfig& c = impl_->config;
  const int C = c.code_size;
  auto t0 = clock::now();
  const ImageFeatures f = m->features->forward(image_to_tensor(gray, c));
  auto t1 = clock::now();
  const torch::Tensor code = m->predictor->forward(f).first.contiguous();  // the mean: the most likely code
  auto t2 = clock::now();
  const torch::Tensor p0 = m->decoder->coarse(torch::zeros({1, C}), f, true).contiguous();
  auto t3 = clock::now();
  // Forward mode: the code basis through the linear part in one batch of C rows, at 1/8, then
  // row-major per pixel (pixels × C) for the upsampling and the factors.
  const torch::Tensor jac = m->decoder->coarse(torch::eye(C), f, false);
  const int h = static_cast<int>(jac.size(2)), w = static_cast<int>(jac.size(3));
  const torch::Tensor j8 = jac.reshape({C, h * w}).t().contiguous();
  auto t4 = clock::now();
  // 1/8 → 1/4 → 1/2 → 1; levels beyond c.levels are still needed on the way to full resolution.
  std::vector<LevelPrediction> fine(3);  // index 0 = 1/4
  const float* src_j = j8.data_ptr<float>();
  const float* src_p = p0.data_ptr<float>();
  for (int i = 0; i < 3; ++i) {
    LevelPrediction& L = fine[i];
    L.width = w << (i + 1);
    L.height = h << (i + 1);
    L.p0 = ImageF(L.width, L.height);
    L.J.resize(static_cast<std::size_t>(L.width) * L.height * C);
    convex_upsample_jacobian(src_j, src_p, L.height / 2, L.width / 2, C, f.up_mask[i].data_ptr<float>(), L.J.data(),
                             L.p0.data(), impl_->threads);
    src_j = L.J.data();
    src_p = L.p0.data();
  }
  auto t5 = clock::now();
  Prediction out;
  out.code = Eigen::Map<const Eigen::VectorXf>(code.data_ptr<float>(), C);
  for (int l = 0; l < c.levels; ++l) {
    LevelPrediction L = std::move(fine[2 - l]);
    L.log_b = tensor_to_image(f.log_b[l]);
    out.levels.push_back(std::move(L));
  }
  auto t6 = clock::now();
  if (timing) *timing = {ms(t0, t1), ms(t1, t2), ms(t2, t3), ms(t3, t4), ms(t4, t5), ms(t5, t6)};
  return out;
}

std::vector<ImageF> DepthNet::decode(const ImageF& gray, const Eigen::VectorXf& code) const {
  c10::InferenceMode guard;
  DepthCodeModel& m = impl_->model;
  const ImageFeatures f = m->features->forward(image_to_tensor(gray, impl_->config));
  torch::Tensor c = torch::from_blob(const_cast<float*>(code.data()), {1, code.size()}, torch::kFloat).clone();
  std::vector<ImageF> out;
  for (const torch::Tensor& p : m->decoder->forward(c, f, true)) out.push_back(tensor_to_image(p));
  return out;
}

}  // namespace df::net
