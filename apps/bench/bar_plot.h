#pragma once
// A bar chart (PNG) of one value per label, e.g. the ATE RMSE of each sequence, with the value
// written above each bar. Missing values (NaN) are drawn as an empty slot marked "n/a".
#include <string>
#include <vector>

namespace df::bench {

struct Bar {
  std::string label;
  double value;  ///< NaN: no value
};

std::string render_bar_plot_png(const std::vector<Bar>& bars, const std::string& title, const std::string& y_label);

}  // namespace df::bench
