#pragma once
// A built report as the viewer's resources: / and /index.html (the page), /data.json (the run's
// data, report_data.h), /plots/<name> (the PNG plots).
#include "viz/resource_store.h"
#include "viz/run_report.h"

namespace df {

void put_report_resources(const BuiltReport& report, ResourceStore& store);

}  // namespace df
