#pragma once
// The live viewer's page as resources of the store (`dfslam run --view`): / and /index.html
// (web/src/live.html), /live.js, /three.min.js and /OrbitControls.js (read from the npm package
// that scripts/setup.sh installs; nothing from another host). The data it polls for is put by
// live_publisher.h.
#include <string>

#include "viz/resource_store.h"
#include "viz/three_sources.h"

namespace df {

/// Without three.js the page says so and still shows the images and numbers.
void put_live_page(ResourceStore& store, const std::string& title, const ThreeSources& three);

}  // namespace df
