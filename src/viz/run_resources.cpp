#include "viz/run_resources.h"

namespace df {

void put_report_resources(const BuiltReport& report, ResourceStore& store) {
  store.put("/index.html", "text/html; charset=utf-8", report.html);
  store.put("/data.json", "application/json", report.data.dump());
  for (const ReportPlot& plot : report.plots) store.put("/plots/" + plot.name, "image/png", plot.png);
}

}  // namespace df
