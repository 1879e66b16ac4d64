#pragma once
// Puts a live run into a ResourceStore, sending only what changed (the page asks /api/version
// which paths are newer than what it has, viewer_server.h):
//   /live/state.json            every update: numbers, stage times, camera, every keyframe's
//                               pose and depth version, the graph's edges, the current frame's state
//   /live/frames/NNNNNN.json    the frames new in update N: [id, t, keyframe, x, y, z, state] with
//                               x, y, z the position in the keyframe's frame (put once, never again)
//   /live/clouds/<id>.bin       a keyframe's points (keyframe frame): uint32 count, count·3 float32,
//                               count·3 uint8, little-endian; put again only when its depth changed
//   /live/frame.jpg, /live/depth.png, /live/sigma.png   the current frame, the newest keyframe's
//                               depth and σ as colour maps with a scale bar
// A client that connects late asks since=0 and gets every frame chunk and cloud: the whole map.
// publish() runs on the caller's thread (the SLAM loop's); the HTTP threads only read the store.
#include <cstddef>
#include <cstdint>

#include "viz/live_options.h"
#include "viz/live_update.h"
#include "viz/resource_store.h"

namespace df {

/// Bytes put into the store by one publish, by kind.
struct LivePublishStats {
  std::size_t state = 0, frames = 0, clouds = 0, images = 0;
  int clouds_sent = 0;
  std::size_t total() const { return state + frames + clouds + images; }
};

class LivePublisher {
 public:
  /// `store` must outlive the publisher.
  LivePublisher(ResourceStore& store, const LiveViewOptions& options);

  void publish(const LiveUpdate& update);
  const LivePublishStats& last() const { return last_; }
  /// Summed over every publish so far.
  const LivePublishStats& total() const { return total_; }
  int updates() const { return updates_; }
  std::size_t bytes_total() const { return bytes_total_; }

 private:
  ResourceStore& store_;
  LiveViewOptions options_;
  int updates_ = 0;
  int frame_chunks_ = 0;
  std::size_t bytes_total_ = 0;
  LivePublishStats last_, total_;
};

/// The binary body of /live/clouds/<id>.bin (format above).
std::string encode_live_cloud(const LiveCloud& cloud);

}  // namespace df
