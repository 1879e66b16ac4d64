#include "slam/map_file.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>

#include "core/checksum.h"
#include "core/error.h"

namespace df {
namespace {

constexpr char kMagic[8] = {'D', 'F', 'S', 'L', 'M', 'A', 'P', '\x1a'};
/// Images of a map are at most this wide or high [pixels] (the network's 256×192 and far more).
constexpr int kMaxImageSide = 1 << 14;
/// Code sizes, pyramid levels and prior keys beyond these are not a map's.
constexpr int kMaxCodeSize = 4096;
constexpr int kMaxLevels = 16;
constexpr int kMaxPriorKeys = 64;
/// A saved rotation's quaternion must be unit to this tolerance.
constexpr double kUnitTolerance = 1e-6;

/// Floats are copied in blocks where the machine is little-endian (as the file), else one by one.
bool host_is_little_endian() {
  const std::uint32_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

void append_le(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(char((v >> (8 * i)) & 0xff));
}

std::uint64_t read_le(std::string_view b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= std::uint64_t(static_cast<unsigned char>(b[at + i])) << (8 * i);
  return v;
}

class Writer {
 public:
  void u8(std::uint8_t v) { out_.push_back(char(v)); }
  void u32(std::uint32_t v) { append_le(out_, v, 4); }
  void i32(int v) { u32(std::uint32_t(v)); }
  void u64(std::uint64_t v) { append_le(out_, v, 8); }
  void f64(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, 8);
    u64(b);
  }
  void f32(float v) {
    std::uint32_t b;
    std::memcpy(&b, &v, 4);
    u32(b);
  }
  void str(const std::string& s) {
    u32(std::uint32_t(s.size()));
    out_ += s;
  }
  void floats(const float* p, std::size_t n) {
    if (host_is_little_endian()) {
      out_.append(reinterpret_cast<const char*>(p), n * sizeof(float));
      return;
    }
    for (std::size_t i = 0; i < n; ++i) f32(p[i]);
  }
  void image(const ImageF& im) {
    i32(im.width());
    i32(im.height());
    floats(im.data(), std::size_t(im.width()) * im.height());
  }
  void vec(const Eigen::VectorXd& v) {
    u32(std::uint32_t(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) f64(v[i]);
  }
  void pose(const SE3d& T) {
    const auto& q = T.quaternion();
    f64(q.w()), f64(q.x()), f64(q.y()), f64(q.z());
    for (int i = 0; i < 3; ++i) f64(T.translation()[i]);
  }
  std::string& str() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(std::string_view in, const std::string& file) : in_(in), file_(file) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_, "corrupted map file: " + what + " (at payload byte " + std::to_string(pos_) + ")");
  }
  void need(std::size_t n, const char* what) const {
    if (n > in_.size() - pos_) fail(std::string("truncated payload reading ") + what);
  }
  std::uint8_t u8(const char* what) {
    need(1, what);
    return std::uint8_t(in_[pos_++]);
  }
  std::uint32_t u32(const char* what) {
    need(4, what);
    const auto v = std::uint32_t(read_le(in_, pos_, 4));
    pos_ += 4;
    return v;
  }
  std::uint64_t u64(const char* what) {
    need(8, what);
    const auto v = read_le(in_, pos_, 8);
    pos_ += 8;
    return v;
  }
  int i32(const char* what) {
    const std::uint32_t u = u32(what);
    int v;
    std::memcpy(&v, &u, 4);
    return v;
  }
  /// A count of items of at least `min_bytes` each that must fit in the rest of the payload.
  std::size_t count(std::size_t min_bytes, const char* what) {
    const std::uint32_t n = u32(what);
    if (min_bytes > 0 && n > (in_.size() - pos_) / min_bytes) fail(std::string("impossible count of ") + what);
    return n;
  }
  int bounded(int lo, int hi, const char* what) {
    const int v = i32(what);
    if (v < lo || v > hi) fail(std::string(what) + " " + std::to_string(v) + " not in [" + std::to_string(lo) + ", " +
                               std::to_string(hi) + "]");
    return v;
  }
  double f64(const char* what) {
    const std::uint64_t b = u64(what);
    double v;
    std::memcpy(&v, &b, 8);
    return v;
  }
  double finite(const char* what) {
    const double v = f64(what);
    if (!std::isfinite(v)) fail(std::string("non-finite ") + what);
    return v;
  }
  float f32(const char* what) {
    const std::uint32_t b = u32(what);
    float v;
    std::memcpy(&v, &b, 4);
    return v;
  }
  std::string str(const char* what) {
    const std::size_t n = count(1, what);
    need(n, what);
    std::string s(in_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  void floats(float* p, std::size_t n, const char* what) {
    need(n * 4, what);
    if (host_is_little_endian()) {
      std::memcpy(p, in_.data() + pos_, n * sizeof(float));
      pos_ += n * sizeof(float);
      return;
    }
    for (std::size_t i = 0; i < n; ++i) p[i] = f32(what);
  }
  /// An image of width × height floats; `w`, `h` ≥ 0 are what it must be (−1: any).
  ImageF image(const char* what, int w = -1, int h = -1) {
    const int iw = bounded(0, kMaxImageSide, what);
    const int ih = bounded(0, kMaxImageSide, what);
    if ((w >= 0 && iw != w) || (h >= 0 && ih != h))
      fail(std::string(what) + " of " + std::to_string(iw) + "x" + std::to_string(ih) + ", not " + std::to_string(w) +
           "x" + std::to_string(h));
    need(std::size_t(iw) * ih * 4, what);
    ImageF im(iw, ih);
    floats(im.data(), std::size_t(iw) * ih, what);
    return im;
  }
  Eigen::VectorXd vec(int size, const char* what) {
    const std::size_t n = count(8, what);
    if (int(n) != size) fail(std::string(what) + " of size " + std::to_string(n) + ", not " + std::to_string(size));
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i) v[i] = finite(what);
    return v;
  }
  SE3d pose(const char* what) {
    Eigen::Quaterniond q;
    q.w() = finite(what), q.x() = finite(what), q.y() = finite(what), q.z() = finite(what);
    Eigen::Vector3d t;
    for (int i = 0; i < 3; ++i) t[i] = finite(what);
    if (std::abs(q.norm() - 1) > kUnitTolerance) fail(std::string(what) + ": rotation quaternion not of unit norm");
    // SO3 renormalises any quaternion it is given; a saved one is unit already, so this moves it by
    // at most an ulp per coefficient (core has no constructor that takes a quaternion as it is).
    return SE3d(q, t);
  }
  std::size_t remaining() const { return in_.size() - pos_; }

 private:
  std::string_view in_;
  std::size_t pos_ = 0;
  const std::string& file_;
};

// Frame record flags.
constexpr std::uint32_t kLost = 1, kRelocalised = 2, kNewKeyframe = 4, kOneWay = 8, kTextureless = 16, kInitial = 32;
// Pair flags.
constexpr std::uint32_t kPairReprojection = 1, kPairGeometric = 2, kPairLoop = 4;
// Value kinds of a prior's linearisation point.
constexpr std::uint8_t kValuePose = 1, kValueVector = 2;

void write_keyframe(Writer& w, const SavedKeyframe& k) {
  w.i32(k.id);
  w.i32(k.frame_id);
  w.f64(k.timestamp);
  w.i32(k.colour.width());
  w.i32(k.colour.height());
  for (int i = 0; i < k.colour.width() * k.colour.height(); ++i) {
    const Rgb8& c = k.colour.data()[i];
    w.u8(c.r), w.u8(c.g), w.u8(c.b);
  }
  w.u32(std::uint32_t(k.pyramid.size()));
  for (const ImageF& im : k.pyramid) w.image(im);
  w.u32(std::uint32_t(k.network.size()));
  for (const ProximityLevel& L : k.network) {
    w.image(L.p0);
    w.u64(L.J.size());
    w.floats(L.J.data(), L.J.size());
    w.image(L.log_b);
  }
  w.vec(k.predicted_code);
  w.pose(k.T_wk);
  w.vec(k.code);
  w.u32(std::uint32_t(k.code_covariance.rows()));
  for (Eigen::Index r = 0; r < k.code_covariance.rows(); ++r)
    for (Eigen::Index c = 0; c < k.code_covariance.cols(); ++c) w.f64(k.code_covariance(r, c));
  w.u32(std::uint32_t(k.features.keypoints.size()));
  for (const Keypoint& p : k.features.keypoints) {
    w.f32(p.pixel.x()), w.f32(p.pixel.y()), w.f32(p.response), w.i32(p.octave);
  }
  w.u32(std::uint32_t(k.features.descriptors.bytes()));
  for (int i = 0; i < k.features.descriptors.size(); ++i)
    for (int b = 0; b < k.features.descriptors.bytes(); ++b) w.u8(k.features.descriptors.row(i)[b]);
}

SavedKeyframe read_keyframe(Reader& r, const MapState& m, int expected_id) {
  SavedKeyframe k;
  k.id = r.i32("keyframe id");
  if (k.id != expected_id) r.fail("keyframe " + std::to_string(expected_id) + " has id " + std::to_string(k.id));
  k.frame_id = r.i32("keyframe frame id");
  k.timestamp = r.finite("keyframe timestamp");
  const int W = m.camera.width, H = m.camera.height;
  const int cw = r.bounded(0, kMaxImageSide, "colour width"), ch = r.bounded(0, kMaxImageSide, "colour height");
  if (cw != W || ch != H) r.fail("colour image of " + std::to_string(cw) + "x" + std::to_string(ch) + ", not the camera's");
  r.need(std::size_t(W) * H * 3, "colour image");
  k.colour = ImageRgb8(W, H);
  for (int i = 0; i < W * H; ++i) {
    Rgb8& c = k.colour.data()[i];
    c.r = r.u8("colour"), c.g = r.u8("colour"), c.b = r.u8("colour");
  }
  const std::size_t levels = r.count(8, "pyramid levels");
  if (levels < std::size_t(m.network_levels) || levels > kMaxLevels)
    r.fail("pyramid of " + std::to_string(levels) + " levels (the network has " + std::to_string(m.network_levels) + ")");
  int w = W, h = H;
  for (std::size_t l = 0; l < levels; ++l) {
    k.pyramid.push_back(r.image("pyramid level", w, h));
    w = (w + 1) / 2, h = (h + 1) / 2;
  }
  const std::size_t nl = r.count(8, "network levels");
  if (int(nl) != m.network_levels) r.fail("keyframe with " + std::to_string(nl) + " network levels");
  for (std::size_t l = 0; l < nl; ++l) {
    const int lw = k.pyramid[l].width(), lh = k.pyramid[l].height();
    ProximityLevel L;
    L.p0 = r.image("P0", lw, lh);
    const std::uint64_t nj = r.u64("J size");
    if (nj != std::uint64_t(lw) * lh * m.code_size) r.fail("J of " + std::to_string(nj) + " floats");
    r.need(nj * 4, "J");
    L.J.resize(nj);
    r.floats(L.J.data(), nj, "J");
    L.log_b = r.image("log b", lw, lh);
    k.network.push_back(std::move(L));
  }
  k.predicted_code = r.vec(m.code_size, "predicted code");
  k.T_wk = r.pose("keyframe pose");
  k.code = r.vec(m.code_size, "code");
  const std::uint32_t cs = r.u32("covariance size");
  if (int(cs) != m.code_size) r.fail("code covariance of size " + std::to_string(cs));
  r.need(std::size_t(cs) * cs * 8, "code covariance");
  k.code_covariance.resize(cs, cs);
  for (std::uint32_t a = 0; a < cs; ++a)
    for (std::uint32_t b = 0; b < cs; ++b) k.code_covariance(a, b) = r.finite("code covariance");
  const std::size_t nk = r.count(16, "keypoints");
  k.features.keypoints.resize(nk);
  for (Keypoint& p : k.features.keypoints) {
    p.pixel.x() = r.f32("keypoint x"), p.pixel.y() = r.f32("keypoint y");
    p.response = r.f32("keypoint response");
    p.octave = r.i32("keypoint octave");
    if (!std::isfinite(p.pixel.x()) || !std::isfinite(p.pixel.y()) || !std::isfinite(p.response))
      r.fail("non-finite keypoint");
  }
  const int db = r.bounded(0, 1024, "descriptor bytes");
  if (nk > 0 && db != FrameFeatures::kBriskDescriptorBytes)
    r.fail("descriptors of " + std::to_string(db) + " bytes (BRISK's are " +
           std::to_string(FrameFeatures::kBriskDescriptorBytes) + ")");
  if (db > 0) k.features.descriptors = Descriptors(db);
  r.need(nk * std::size_t(db), "descriptors");
  std::vector<std::uint8_t> row(static_cast<std::size_t>(db));
  for (std::size_t i = 0; i < nk; ++i) {
    for (int b = 0; b < db; ++b) row[b] = r.u8("descriptor");
    k.features.descriptors.push_back(row.data());
  }
  return k;
}

void write_record(Writer& w, const FrameRecord& f) {
  w.i32(f.id);
  w.f64(f.timestamp);
  w.i32(f.keyframe);
  w.pose(f.T_kc);
  w.u32((f.lost ? kLost : 0u) | (f.relocalised ? kRelocalised : 0u) | (f.new_keyframe ? kNewKeyframe : 0u) |
        (f.one_way ? kOneWay : 0u) | (f.textureless ? kTextureless : 0u) | (f.initial ? kInitial : 0u));
  w.f64(f.inlier_ratio);
  w.f64(f.error);
}

FrameRecord read_record(Reader& r, int keyframes) {
  FrameRecord f;
  f.id = r.i32("frame id");
  f.timestamp = r.finite("frame timestamp");
  f.keyframe = r.bounded(-1, keyframes - 1, "frame's keyframe");
  f.T_kc = r.pose("frame pose T_kc");
  const std::uint32_t flags = r.u32("frame flags");
  if (flags & ~std::uint32_t(kLost | kRelocalised | kNewKeyframe | kOneWay | kTextureless | kInitial)) r.fail("unknown frame flags");
  f.lost = flags & kLost, f.relocalised = flags & kRelocalised, f.new_keyframe = flags & kNewKeyframe;
  f.one_way = flags & kOneWay, f.textureless = flags & kTextureless, f.initial = flags & kInitial;
  if (!f.lost && f.keyframe < 0) r.fail("tracked frame " + std::to_string(f.id) + " without a keyframe");
  f.inlier_ratio = r.f64("frame inlier ratio");
  f.error = r.f64("frame error");
  return f;
}

void write_prior(Writer& w, const SavedPrior& p) {
  const LinearFactor& L = p.linear;
  w.u32(std::uint32_t(L.keys.size()));
  for (std::size_t k = 0; k < L.keys.size(); ++k) {
    w.u8(std::uint8_t(L.keys[k].kind()));
    w.u32(L.keys[k].index());
    const Values::Variable& v = p.linearization_points.at(L.keys[k]);
    if (const SE3d* T = std::get_if<SE3d>(&v)) {
      w.u8(kValuePose);
      w.pose(*T);
    } else {
      w.u8(kValueVector);
      w.vec(std::get<Eigen::VectorXd>(v));
    }
  }
  for (Eigen::Index r = 0; r < L.H.rows(); ++r)
    for (Eigen::Index c = 0; c < L.H.cols(); ++c) w.f64(L.H(r, c));
  for (Eigen::Index r = 0; r < L.g.size(); ++r) w.f64(L.g[r]);
  w.f64(L.error);
}

SavedPrior read_prior(Reader& r, const MapState& m) {
  const std::size_t n = r.count(6, "prior keys");
  if (n == 0 || n > kMaxPriorKeys) r.fail("a linear prior over " + std::to_string(n) + " keys");
  std::vector<Key> keys;
  std::vector<int> dims;
  Values points;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint8_t kind = r.u8("prior key kind");
    const std::uint32_t index = r.u32("prior key index");
    if (index >= m.keyframes.size()) r.fail("a linear prior on keyframe " + std::to_string(index) + ", not in the map");
    const std::uint8_t type = r.u8("prior value kind");
    Key key;
    if (kind == std::uint8_t(Key::Kind::kKeyframePose) && type == kValuePose) {
      key = Key::keyframe_pose(index);
      points.insert(key, r.pose("prior linearisation pose"));
      dims.push_back(SE3d::kDoF);
    } else if (kind == std::uint8_t(Key::Kind::kKeyframeCode) && type == kValueVector) {
      key = Key::keyframe_code(index);
      points.insert(key, r.vec(m.code_size, "prior linearisation code"));
      dims.push_back(m.code_size);
    } else {
      r.fail("a linear prior on a key that is neither a keyframe pose nor a code");
    }
    if (!keys.empty() && !(keys.back() < key)) r.fail("a linear prior's keys out of order or repeated");
    keys.push_back(key);
  }
  std::size_t d = 0;
  for (int k : dims) d += std::size_t(k);
  r.need(d * (d + 1) * 8, "prior");  // before H is allocated
  SavedPrior p;
  p.linear = LinearFactor(keys, dims);
  for (std::size_t a = 0; a < d; ++a)
    for (std::size_t b = 0; b < d; ++b) p.linear.H(a, b) = r.finite("prior H");
  for (std::size_t a = 0; a < d; ++a) p.linear.g[a] = r.finite("prior g");
  p.linear.error = r.finite("prior error");
  p.linearization_points = std::move(points);
  return p;
}

}  // namespace

std::string pack_map_payload(std::string_view payload, std::uint32_t version) {
  std::string out(kMagic, sizeof kMagic);
  append_le(out, version, 4);
  append_le(out, 0, 4);
  append_le(out, payload.size(), 8);
  append_le(out, fnv1a64(payload), 8);
  out += payload;
  return out;
}

std::string encode_map(const MapState& m) {
  Writer w;
  w.u64(m.model_hash);
  w.f64(m.camera.fx), w.f64(m.camera.fy), w.f64(m.camera.cx), w.f64(m.camera.cy);
  w.i32(m.camera.width), w.i32(m.camera.height);
  w.f64(m.avg_depth);
  w.i32(m.code_size);
  w.i32(m.network_levels);
  w.str(m.factors);
  w.pose(m.gauge_pose);
  w.u32(std::uint32_t(m.keyframes.size()));
  for (const SavedKeyframe& k : m.keyframes) write_keyframe(w, k);
  w.u32(std::uint32_t(m.records.size()));
  for (const FrameRecord& f : m.records) write_record(w, f);
  w.u32(std::uint32_t(m.pairs.size()));
  for (const SavedPair& p : m.pairs) {
    w.i32(p.i), w.i32(p.j);
    w.u32((p.reprojection ? kPairReprojection : 0u) | (p.geometric ? kPairGeometric : 0u) | (p.loop ? kPairLoop : 0u));
  }
  w.u32(std::uint32_t(m.priors.size()));
  for (const SavedPrior& p : m.priors) write_prior(w, p);
  return pack_map_payload(w.str());
}

MapState decode_map(std::string_view b, const std::string& file) {
  if (b.size() < sizeof kMagic || std::memcmp(b.data(), kMagic, sizeof kMagic) != 0)
    throw InputError(file, "not a dfslam map file (no DFSLMAP magic)");
  if (b.size() < kMapHeaderBytes)
    throw InputError(file, "truncated map file: " + std::to_string(b.size()) + " bytes, shorter than its header");
  const auto version = std::uint32_t(read_le(b, 8, 4));
  if (version != kMapFileVersion)
    throw InputError(file, "map file version " + std::to_string(version) + ", this program reads version " +
                               std::to_string(kMapFileVersion));
  const std::uint64_t size = read_le(b, 16, 8);
  const std::uint64_t have = b.size() - kMapHeaderBytes;
  if (size > have)
    throw InputError(file, "truncated map file: the header says " + std::to_string(size) + " payload bytes, the file has " +
                               std::to_string(have));
  if (size < have)
    throw InputError(file, "map file with " + std::to_string(have - size) + " trailing bytes after its payload");
  const std::string_view payload = b.substr(kMapHeaderBytes);
  if (fnv1a64(payload) != read_le(b, 24, 8)) throw InputError(file, "corrupted map file: checksum mismatch");

  Reader r(payload, file);
  MapState m;
  m.model_hash = r.u64("model hash");
  m.camera.fx = r.finite("camera fx"), m.camera.fy = r.finite("camera fy");
  m.camera.cx = r.finite("camera cx"), m.camera.cy = r.finite("camera cy");
  m.camera.width = r.bounded(1, kMaxImageSide, "camera width");
  m.camera.height = r.bounded(1, kMaxImageSide, "camera height");
  if (!(m.camera.fx > 0 && m.camera.fy > 0)) r.fail("camera focal lengths not positive");
  m.avg_depth = r.finite("average depth");
  if (!(m.avg_depth > 0)) r.fail("average depth not positive");
  m.code_size = r.bounded(1, kMaxCodeSize, "code size");
  m.network_levels = r.bounded(1, kMaxLevels, "network levels");
  m.factors = r.str("factor set");
  m.gauge_pose = r.pose("gauge pose");
  const std::size_t nk = r.count(64, "keyframes");
  for (std::size_t k = 0; k < nk; ++k) m.keyframes.push_back(read_keyframe(r, m, int(k)));
  const std::size_t nr = r.count(60, "frame records");
  for (std::size_t i = 0; i < nr; ++i) m.records.push_back(read_record(r, int(nk)));
  const std::size_t np = r.count(12, "keyframe pairs");
  for (std::size_t i = 0; i < np; ++i) {
    SavedPair p;
    p.i = r.bounded(0, int(nk) - 1, "pair keyframe i");
    p.j = r.bounded(0, int(nk) - 1, "pair keyframe j");
    if (p.i >= p.j) r.fail("keyframe pair (" + std::to_string(p.i) + ", " + std::to_string(p.j) + ") not ordered");
    if (!m.pairs.empty() && std::make_pair(m.pairs.back().i, m.pairs.back().j) >= std::make_pair(p.i, p.j))
      r.fail("keyframe pairs out of order or repeated");
    const std::uint32_t flags = r.u32("pair flags");
    if (flags & ~std::uint32_t(kPairReprojection | kPairGeometric | kPairLoop)) r.fail("unknown pair flags");
    p.reprojection = flags & kPairReprojection, p.geometric = flags & kPairGeometric, p.loop = flags & kPairLoop;
    m.pairs.push_back(p);
  }
  const std::size_t npr = r.count(20, "linear priors");
  for (std::size_t i = 0; i < npr; ++i) m.priors.push_back(read_prior(r, m));
  if (r.remaining() != 0) r.fail(std::to_string(r.remaining()) + " bytes left after the last section");
  return m;
}

void save_map_file(const std::filesystem::path& path, const MapState& map, Overwrite overwrite) {
  write_file_atomic(path, encode_map(map), overwrite);
}

MapState load_map_file(const std::filesystem::path& path) {
  // One read of the known size (io's read_file grows a string stream, several copies of a map).
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return decode_map(read_file(path), path.string());  // its errors
  std::ifstream in(path, std::ios::binary);
  const auto size = std::filesystem::file_size(path, ec);
  if (!in || ec) throw InputError(path.string(), "cannot open the map file");
  std::string bytes(size, '\0');
  if (!in.read(bytes.data(), std::streamsize(size))) throw InputError(path.string(), "cannot read the map file");
  return decode_map(bytes, path.string());
}

std::uint64_t model_folder_hash(const std::string& folder) {
  const std::filesystem::path root(folder);
  std::string all;
  for (const char* name : {"config.json", "weights.pt"}) all += read_file(root / name);
  return fnv1a64(all);
}

std::string hash_hex(std::uint64_t hash) {
  char s[24];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(hash));
  return s;
}

void check_map_identity(const MapState& m, const MapIdentity& c, const std::string& file) {
  std::string differs;
  auto add = [&](const std::string& what) { differs += (differs.empty() ? "" : "; ") + what; };
  if (c.model_hash != 0 && m.model_hash != c.model_hash)
    add("network weights (map " + hash_hex(m.model_hash) + ", model " + hash_hex(c.model_hash) + ")");
  const PinholeCamera& a = m.camera;
  const PinholeCamera& b = c.camera;
  if (a.fx != b.fx || a.fy != b.fy || a.cx != b.cx || a.cy != b.cy || a.width != b.width || a.height != b.height) {
    char s[256];
    std::snprintf(s, sizeof s, "camera (map %dx%d fx %g fy %g cx %g cy %g, network %dx%d fx %g fy %g cx %g cy %g)",
                  a.width, a.height, a.fx, a.fy, a.cx, a.cy, b.width, b.height, b.fx, b.fy, b.cx, b.cy);
    add(s);
  }
  if (m.avg_depth != c.avg_depth)
    add("average depth a (map " + std::to_string(m.avg_depth) + " m, network " + std::to_string(c.avg_depth) + " m)");
  if (m.code_size != c.code_size)
    add("code size (map " + std::to_string(m.code_size) + ", network " + std::to_string(c.code_size) + ")");
  if (m.network_levels != c.network_levels)
    add("network levels (map " + std::to_string(m.network_levels) + ", network " + std::to_string(c.network_levels) + ")");
  if (!differs.empty()) throw InputError(file, "the map was made with another network or camera: " + differs);
}

MapInfo map_info(const MapState& m) {
  MapInfo i;
  i.keyframes = int(m.keyframes.size());
  i.frames = int(m.records.size());
  for (const FrameRecord& r : m.records) i.tracked += !r.lost;
  i.pairs = int(m.pairs.size());
  for (const SavedPair& p : m.pairs) {
    i.reprojection_pairs += p.reprojection;
    i.geometric_pairs += p.geometric;
    i.loop_pairs += p.loop;
  }
  i.priors = int(m.priors.size());
  i.factors = 2 * (i.pairs + i.reprojection_pairs + i.geometric_pairs) + i.keyframes + (i.keyframes > 0) + i.priors;
  for (const SavedKeyframe& k : m.keyframes) i.keypoints += k.features.size();
  return i;
}

}  // namespace df
