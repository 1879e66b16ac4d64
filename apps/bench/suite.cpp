#include "apps/bench/suite.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "apps/bench/metrics.h"
#include "apps/bench/published.h"
#include "core/error.h"
#include "io/atomic_file.h"

namespace df::bench {
namespace {
namespace fs = std::filesystem;

// yaml-cpp marks are 0-based; people count lines from 1.
int line_of(const YAML::Node& n) { return n.Mark().line + 1; }

class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const std::string& message) const {
    throw InputError(file_, at.IsDefined() ? line_of(at) : 0, field, message);
  }

  /// Refuses keys outside `allowed`, so that a typo never leaves a default in place silently.
  void only_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where) const {
    if (!map.IsMap()) fail(map, where, "must be a mapping");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, where + "." + key, "unknown key '" + key + "' (expected one of: " + list + ")");
      }
    }
  }

  template <typename T>
  T get(const YAML::Node& map, const std::string& key, const std::string& where, T fallback) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull()) return fallback;
    if (!n.IsScalar()) fail(n, where + "." + key, "must be a single value");
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, where + "." + key, "'" + n.Scalar() + "' has the wrong type");
    }
  }

  SuiteSequence sequence(const YAML::Node& n, int index) const {
    const std::string where = "sequences[" + std::to_string(index) + "]";
    only_keys(n, {"name", "synth", "dataset", "kind", "paper", "hz", "first", "max_frames"}, where);
    SuiteSequence s;
    s.line = line_of(n);
    s.name = get<std::string>(n, "name", where, "");
    if (s.name.empty()) fail(n, where + ".name", "every sequence needs a name");
    // Names become folder names under DIR/sequences and DIR/runs.
    if (s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") != std::string::npos ||
        s.name[0] == '.')
      fail(n["name"], where + ".name", "'" + s.name + "': use letters, digits, '_', '-' and '.' only");
    const bool has_synth = n["synth"].IsDefined(), has_dataset = n["dataset"].IsDefined();
    if (has_synth == has_dataset) fail(n, where, "sequence '" + s.name + "' needs exactly one of 'synth:' and 'dataset:'");
    if (has_synth) {
      const YAML::Node g = n["synth"];
      only_keys(g, {"scene", "motion", "frames", "seed", "trajectory_seed", "size"}, where + ".synth");
      s.generated = true;
      s.spec.scene = get<std::string>(g, "scene", where + ".synth", s.spec.scene);
      s.spec.motion = get<std::string>(g, "motion", where + ".synth", s.spec.motion);
      s.spec.frames = get<int>(g, "frames", where + ".synth", s.spec.frames);
      s.spec.seed = get<int>(g, "seed", where + ".synth", s.spec.seed);
      s.spec.trajectory_seed = get<int>(g, "trajectory_seed", where + ".synth", s.spec.trajectory_seed);
      s.spec.size = get<std::string>(g, "size", where + ".synth", "320x240");
      try {
        s.spec.validate();
      } catch (const UsageError& e) {
        fail(g, where + ".synth", e.what());
      }
      if (n["kind"].IsDefined()) fail(n["kind"], where + ".kind", "a generated sequence has no kind (it is TUM layout)");
    } else {
      s.path = get<std::string>(n, "dataset", where, "");
      if (s.path.empty()) fail(n["dataset"], where + ".dataset", "an empty path");
      s.kind = get<std::string>(n, "kind", where, "");
      static const std::set<std::string> kinds = {"tum", "icl", "euroc", "scannet", "images"};
      if (!s.kind.empty() && !kinds.count(s.kind))
        fail(n["kind"], where + ".kind", "'" + s.kind + "' (expected tum, icl, euroc, scannet or images)");
    }
    s.paper = get<std::string>(n, "paper", where, "");
    if (!s.paper.empty() && !is_published_id(s.paper))
      fail(n["paper"], where + ".paper", "'" + s.paper + "' is in none of the paper's tables (known: " + published_ids() + ")");
    s.hz = get<double>(n, "hz", where, 30.0);
    if (!(s.hz > 0)) fail(n["hz"], where + ".hz", "must be > 0");
    s.first = get<int>(n, "first", where, 0);
    s.max_frames = get<int>(n, "max_frames", where, 0);
    if (s.first < 0) fail(n["first"], where + ".first", "must be >= 0");
    if (s.max_frames < 0) fail(n["max_frames"], where + ".max_frames", "must be >= 0 (0: all)");
    return s;
  }

  SuiteConfiguration configuration(const YAML::Node& n, int index) const {
    const std::string where = "configurations[" + std::to_string(index) + "]";
    only_keys(n, {"name", "factors", "connections", "realtime", "options"}, where);
    SuiteConfiguration c;
    c.line = line_of(n);
    c.name = get<std::string>(n, "name", where, "");
    if (c.name.empty()) fail(n, where + ".name", "every configuration needs a name");
    if (c.name.find_first_of("/\\ ") != std::string::npos || c.name[0] == '.')
      fail(n["name"], where + ".name", "'" + c.name + "': no '/', '\\', spaces or leading '.' (it names folders)");
    c.factors = get<std::string>(n, "factors", where, "");
    static const std::set<std::string> factor_sets = {"pho", "pho+rep", "pho+geo", "all"};
    if (!c.factors.empty() && !factor_sets.count(c.factors))
      fail(n["factors"], where + ".factors", "'" + c.factors + "' (expected pho, pho+rep, pho+geo or all)");
    if (n["connections"].IsDefined()) {
      c.connections = get<int>(n, "connections", where, 0);
      if (*c.connections < 1) fail(n["connections"], where + ".connections", "must be >= 1");
    }
    c.realtime = get<bool>(n, "realtime", where, false);
    if (n["options"].IsDefined()) {
      const YAML::Node o = n["options"];
      if (!o.IsMap()) fail(o, where + ".options", "must be a mapping of option overrides (as `dfslam config --dump`)");
      c.options_line = line_of(o);
      YAML::Emitter e;
      e << o;
      c.options_yaml = e.c_str();
    }
    return c;
  }

  SuiteBound bound(const YAML::Node& n, int index, const std::set<std::string>& sequences,
                   const std::set<std::string>& configurations) const {
    const std::string where = "bounds[" + std::to_string(index) + "]";
    only_keys(n, {"metric", "max", "min", "sequence", "configuration"}, where);
    SuiteBound b;
    b.line = line_of(n);
    b.metric = get<std::string>(n, "metric", where, "");
    if (b.metric.empty()) fail(n, where + ".metric", "every bound needs a metric");
    const auto& known = metric_names();
    if (std::find(known.begin(), known.end(), b.metric) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      fail(n["metric"], where + ".metric", "unknown metric '" + b.metric + "' (expected one of: " + list + ")");
    }
    const bool has_max = n["max"].IsDefined(), has_min = n["min"].IsDefined();
    if (has_max == has_min) fail(n, where, "a bound on '" + b.metric + "' needs exactly one of 'max:' and 'min:'");
    b.is_max = has_max;
    const char* key = has_max ? "max" : "min";
    b.limit = get<double>(n, key, where, std::nan(""));
    if (!std::isfinite(b.limit)) fail(n[key], where + "." + key, "must be a finite number");
    b.sequence = get<std::string>(n, "sequence", where, "");
    if (n["sequence"].IsDefined() && !sequences.count(b.sequence))
      fail(n["sequence"], where + ".sequence", "no sequence named '" + b.sequence + "'");
    b.configuration = get<std::string>(n, "configuration", where, "");
    if (n["configuration"].IsDefined() && !configurations.count(b.configuration))
      fail(n["configuration"], where + ".configuration", "no configuration named '" + b.configuration + "'");
    return b;
  }

  Suite suite(const YAML::Node& root, const std::string& data_root_override) const {
    Suite s;
    s.file = file_;
    if (!root.IsDefined() || root.IsNull()) throw InputError(file_, "is empty");
    only_keys(root, {"name", "description", "data_root", "tables", "sequences", "configurations", "bounds"}, "suite");
    s.name = get<std::string>(root, "name", "suite", fs::path(file_).stem().string());
    s.data_root = data_root_override.empty() ? get<std::string>(root, "data_root", "suite", "") : data_root_override;
    const YAML::Node seqs = root["sequences"], cfgs = root["configurations"];
    if (!seqs.IsDefined() || !seqs.IsSequence() || seqs.size() == 0)
      fail(seqs.IsDefined() ? seqs : root, "sequences", "a suite needs a non-empty list 'sequences:'");
    if (!cfgs.IsDefined() || !cfgs.IsSequence() || cfgs.size() == 0)
      fail(cfgs.IsDefined() ? cfgs : root, "configurations", "a suite needs a non-empty list 'configurations:'");
    std::set<std::string> sequence_names, config_names;
    for (std::size_t i = 0; i < seqs.size(); ++i) {
      SuiteSequence q = sequence(seqs[i], static_cast<int>(i));
      if (!sequence_names.insert(q.name).second)
        fail(seqs[i]["name"], "sequences", "a second sequence named '" + q.name + "'");
      if (!q.generated && !s.data_root.empty() && fs::path(q.path).is_relative())
        q.path = (fs::path(s.data_root) / q.path).lexically_normal().string();
      s.sequences.push_back(std::move(q));
    }
    for (std::size_t i = 0; i < cfgs.size(); ++i) {
      SuiteConfiguration c = configuration(cfgs[i], static_cast<int>(i));
      if (!config_names.insert(c.name).second)
        fail(cfgs[i]["name"], "configurations", "a second configuration named '" + c.name + "'");
      s.configurations.push_back(std::move(c));
    }
    s.depth_configuration = s.trajectory_configuration = s.configurations.front().name;
    if (root["tables"].IsDefined()) {
      const YAML::Node t = root["tables"];
      only_keys(t, {"depth", "trajectory"}, "tables");
      for (auto [key, target] : {std::pair{"depth", &s.depth_configuration}, {"trajectory", &s.trajectory_configuration}}) {
        if (!t[key].IsDefined()) continue;
        *target = get<std::string>(t, key, "tables", "");
        if (!config_names.count(*target))
          fail(t[key], std::string("tables.") + key, "no configuration named '" + *target + "'");
      }
    }
    if (root["bounds"].IsDefined()) {
      const YAML::Node bs = root["bounds"];
      if (!bs.IsSequence())
        fail(bs, "bounds", "must be a list of {metric:, max: or min:, [sequence:], [configuration:]}");
      for (std::size_t i = 0; i < bs.size(); ++i)
        s.bounds.push_back(bound(bs[i], static_cast<int>(i), sequence_names, config_names));
    }
    return s;
  }

 private:
  std::string file_;
};

}  // namespace

Suite parse_suite(std::string_view yaml, const std::string& source_name, const std::string& data_root_override) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, e.mark.line + 1, "", "not valid YAML: " + e.msg);
  }
  return Parser(source_name).suite(root, data_root_override);
}

Suite read_suite_file(const std::string& path, const std::string& data_root_override) {
  Suite s = parse_suite(read_file(path), path, data_root_override);
  // A data root written in the file is relative to the file, so a suite works from any folder.
  if (data_root_override.empty() && !s.data_root.empty() && fs::path(s.data_root).is_relative()) {
    const std::string root = (fs::path(path).parent_path() / s.data_root).lexically_normal().string();
    return parse_suite(read_file(path), path, root);
  }
  return s;
}

}  // namespace df::bench
