#pragma once
// Shared fixtures of the system tests: the shipped network (loaded once per test program) and
// small generated sequences (rendered once per test program into a temporary folder).
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "../io/io_test_util.h"
#include "net/depth_net.h"
#include "slam/system.h"
#include "synth/generator.h"

namespace df::test {

inline const net::DepthNet& shipped_network() {
  static const net::DepthNet net = [] {
    net::NetOptions o;
    o.threads = 2;
    return net::DepthNet::load(net::default_model_path(), o);
  }();
  return net;
}

/// A generated sequence at 320×240 (the network camera's field of view), cached per process.
inline std::string generated_sequence(const std::string& scene, const std::string& motion, int frames, int seed,
                                      double speed = 1.0) {
  static TempDir dir;
  static std::map<std::string, std::string> made;
  const std::string name = scene + "_" + motion + "_" + std::to_string(frames) + "_" + std::to_string(seed) + "_" +
                           std::to_string(int(100 * speed));
  auto it = made.find(name);
  if (it != made.end()) return it->second;
  synth::SequenceSpec spec;
  spec.scene = scene;
  spec.motion = motion;
  spec.frames = frames;
  spec.seed = seed;
  spec.size = "320x240";
  synth::SynthOptions o;
  o.render.threads = 2;
  o.trajectory.speed = speed;
  const std::string folder = dir / name;
  synth::generate_sequence(spec, o, folder, false);
  return made[name] = folder;
}

/// The system's options for tests: deterministic threads, otherwise the defaults.
inline SystemConfig test_config(const std::string& factors = "pho+rep") {
  SystemConfig c;
  c.slam.mapping.factors = factors;
  return c;
}

}  // namespace df::test
