#include "net/net_config.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "io/atomic_file.h"

namespace df::net {

PinholeCamera NetConfig::camera(int level) const {
  PinholeCamera c;
  c.fx = fx; c.fy = fy; c.cx = cx; c.cy = cy; c.width = width; c.height = height;
  return level == 0 ? c : c.at_level(level);
}

void NetConfig::validate(const std::string& what) const {
  auto fail = [&](const char* field, const std::string& msg) { throw InputError(what, 0, field, msg); };
  // The code path starts on a 1/32 grid and the outputs are at 1/4, 1/2, 1: sizes must divide.
  if (width <= 0 || height <= 0 || width % 32 != 0 || height % 32 != 0)
    fail("width", "input size must be a positive multiple of 32, got " + std::to_string(width) + "x" + std::to_string(height));
  if (!(avg_depth > 0)) fail("avg_depth", "must be > 0");
  if (code_size < 1) fail("code_size", "must be >= 1");
  if (levels < 1 || levels > 3) fail("levels", "must be 1, 2 or 3");
  if (feature_channels.size() != 5) fail("feature_channels", "needs 5 widths");
  if (decoder_channels.size() != 3) fail("decoder_channels", "needs 3 widths (1/32, 1/16, 1/8)");
  for (int c : feature_channels) if (c < 1) fail("feature_channels", "widths must be >= 1");
  for (int c : decoder_channels) if (c < 1) fail("decoder_channels", "widths must be >= 1");
  if (encoder_channels < 1) fail("encoder_channels", "must be >= 1");
}

NetConfig load_net_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the network config");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw InputError(path, std::string("not valid JSON: ") + e.what());
  }
  NetConfig c;
  auto get = [&](const char* key, auto& value) {
    if (!j.contains(key)) throw InputError(path, 0, key, "missing field");
    try {
      value = j.at(key).get<std::decay_t<decltype(value)>>();
    } catch (const std::exception& e) {
      throw InputError(path, 0, key, std::string("wrong type: ") + e.what());
    }
  };
  get("width", c.width); get("height", c.height);
  get("fx", c.fx); get("fy", c.fy); get("cx", c.cx); get("cy", c.cy);
  get("avg_depth", c.avg_depth); get("code_size", c.code_size); get("levels", c.levels);
  get("feature_channels", c.feature_channels); get("decoder_channels", c.decoder_channels);
  get("encoder_channels", c.encoder_channels);
  c.validate(path);
  return c;
}

void save_net_config(const NetConfig& c, const std::string& path) {
  nlohmann::json j;
  j["width"] = c.width; j["height"] = c.height;
  j["fx"] = c.fx; j["fy"] = c.fy; j["cx"] = c.cx; j["cy"] = c.cy;
  j["avg_depth"] = c.avg_depth; j["code_size"] = c.code_size; j["levels"] = c.levels;
  j["feature_channels"] = c.feature_channels; j["decoder_channels"] = c.decoder_channels;
  j["encoder_channels"] = c.encoder_channels;
  write_file_atomic(path, j.dump(2) + "\n", Overwrite::kYes);
}

}  // namespace df::net
