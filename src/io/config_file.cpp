#include "io/config_file.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <utility>
#include <set>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "io/atomic_file.h"

namespace df {
namespace {

std::string quote(const std::string& s) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << s;
  return e.c_str();
}

std::string format_double(double v) {
  // Shortest text that reads back to the same double (std::to_chars), always recognisably a float.
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

/// "[1, 256]", ">= 0", "> 0", "(0, 1]": the range as people write it.
std::string describe(const Range& r) {
  auto num = [](double v) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof(buf), v);
    return std::string(buf, res.ptr);
  };
  const bool lo = std::isfinite(r.min), hi = std::isfinite(r.max);
  if (lo && hi)
    return std::string(r.min_open ? "(" : "[") + num(r.min) + ", " + num(r.max) + (r.max_open ? ")" : "]");
  if (lo) return std::string(r.min_open ? "> " : ">= ") + num(r.min);
  if (hi) return std::string(r.max_open ? "< " : "<= ") + num(r.max);
  return "any number";
}

class YamlDumper : public OptionsVisitor {
 public:
  void field(const char* name, bool& v, const char* doc) override { line(name, v ? "true" : "false", doc); }
  void field(const char* name, int& v, const char* doc) override { line(name, std::to_string(v), doc); }
  void field(const char* name, double& v, const char* doc) override { line(name, format_double(v), doc); }
  void field(const char* name, std::string& v, const char* doc) override { line(name, quote(v), doc); }
  std::string str() const { return out_.str(); }

 protected:
  void begin_section(const char* name, const char* doc) override {
    if (depth_ == 0 && out_.tellp() > 0) out_ << "\n";
    comment(doc);
    out_ << indent() << name << ":\n";
    ++depth_;
  }
  void end_section() override { --depth_; }
  void range(const char*, const Range& r) override { range_ = r; }

 private:
  std::string indent() const { return std::string(2 * depth_, ' '); }
  void comment(const char* doc) {
    if (doc && *doc) out_ << indent() << "# " << doc << "\n";
  }
  void line(const char* name, const std::string& value, const char* doc) {
    comment(doc);
    if (range_) out_ << indent() << "# accepted: " << describe(*range_) << "\n";
    range_.reset();
    out_ << indent() << name << ": " << value << "\n";
  }
  std::ostringstream out_;
  int depth_ = 0;
  std::optional<Range> range_;  // of the next field
};

class YamlLoader : public OptionsVisitor {
 public:
  YamlLoader(YAML::Node root, std::string source) : source_(std::move(source)) { stack_.push_back({root, ""}); }

  void field(const char* name, bool& v, const char* doc) override { read(name, v, "true or false"); }
  void field(const char* name, int& v, const char* doc) override { read_int(name, v); }
  void field(const char* name, double& v, const char* doc) override { read(name, v, "a number"); }
  void field(const char* name, std::string& v, const char* doc) override { read(name, v, "a string"); }

  /// Keys present in the file that no options struct declared.
  void check_all_used() const { check_unknown(stack_.front()); }

 protected:
  void begin_section(const char* name, const char* doc) override {
    Level& top = stack_.back();
    top.known.insert(name);
    YAML::Node child;
    if (top.node && top.node.IsMap() && top.node[name]) {
      child = top.node[name];
      if (!child.IsMap() && !child.IsNull())
        throw InputError(source_, child.Mark().line + 1, path(name), "expected a mapping of options");
    }
    stack_.push_back({child, path(name)});
  }
  void end_section() override {
    check_unknown(stack_.back());
    stack_.pop_back();
  }
  void range(const char*, const Range& r) override { range_ = r; }

 private:
  struct Level {
    YAML::Node node;  // null when the file does not mention this section
    std::string path;
    std::set<std::string> known;
  };

  std::string path(const char* name) const {
    const std::string& p = stack_.back().path;
    return p.empty() ? name : p + "." + name;
  }

  /// The node of `name` in the current mapping, or a null node when the file leaves it out.
  YAML::Node node_of(const char* name) {
    Level& top = stack_.back();
    top.known.insert(name);
    if (!top.node || !top.node.IsMap() || !top.node[name]) return YAML::Node(YAML::NodeType::Undefined);
    return top.node[name];
  }

  template <typename T>
  void read(const char* name, T& v, const char* expected) {
    const std::optional<Range> r = std::exchange(range_, std::nullopt);
    const YAML::Node n = node_of(name);
    if (!n.IsDefined()) return;
    T parsed{};
    try {
      if (!n.IsScalar()) throw YAML::BadConversion(n.Mark());
      parsed = n.as<T>();
      if constexpr (std::is_same_v<T, double>) {
        if (!std::isfinite(parsed)) throw YAML::BadConversion(n.Mark());
      }
    } catch (const YAML::BadConversion&) {
      throw InputError(source_, n.Mark().line + 1, path(name), std::string("expected ") + expected);
    }
    if constexpr (std::is_same_v<T, double>) check(n, name, parsed, r);
    v = parsed;
  }

  /// Integers apart, so that a number too large for an int or with a fraction says so instead of
  /// "expected an integer".
  void read_int(const char* name, int& v) {
    const std::optional<Range> r = std::exchange(range_, std::nullopt);
    const YAML::Node n = node_of(name);
    if (!n.IsDefined()) return;
    const int line = n.Mark().line + 1;
    double d = 0;
    try {
      if (!n.IsScalar()) throw YAML::BadConversion(n.Mark());
      d = n.as<double>();
    } catch (const YAML::BadConversion&) {
      throw InputError(source_, line, path(name), "expected an integer, got '" + (n.IsScalar() ? n.Scalar() : "a list or mapping") + "'");
    }
    if (!std::isfinite(d) || d != std::floor(d))
      throw InputError(source_, line, path(name), "expected an integer, got '" + n.Scalar() + "'");
    check(n, name, d, r);
    if (d < std::numeric_limits<int>::min() || d > std::numeric_limits<int>::max())
      throw InputError(source_, line, path(name), n.Scalar() + " is out of the range of an integer");
    try {
      v = n.as<int>();
    } catch (const YAML::BadConversion&) {  // e.g. "1e3": a whole number, but not in integer syntax
      v = static_cast<int>(d);
    }
  }

  void check(const YAML::Node& n, const char* name, double value, const std::optional<Range>& r) const {
    if (r && !r->contains(value))
      throw InputError(source_, n.Mark().line + 1, path(name), n.Scalar() + " is out of range; accepted: " + describe(*r));
  }

  void check_unknown(const Level& level) const {
    if (!level.node || !level.node.IsMap()) return;
    for (const auto& kv : level.node) {
      const std::string key = kv.first.Scalar();
      if (!level.known.count(key)) {
        const std::string full = level.path.empty() ? key : level.path + "." + key;
        throw InputError(source_, kv.first.Mark().line + 1, full,
                         "unknown option (`dfslam config --dump` lists every option)");
      }
    }
  }

  std::string source_;
  std::vector<Level> stack_;
  std::optional<Range> range_;  // of the next field
};

/// Checks the current values against their ranges (the defaults, or values set in code).
class RangeChecker : public OptionsVisitor {
 public:
  void field(const char*, bool&, const char*) override { range_.reset(); }
  void field(const char* name, int& v, const char*) override { check(name, v); }
  void field(const char* name, double& v, const char*) override { check(name, v); }
  void field(const char*, std::string&, const char*) override { range_.reset(); }

 protected:
  void begin_section(const char* name, const char*) override { path_.push_back(name); }
  void end_section() override { path_.pop_back(); }
  void range(const char*, const Range& r) override { range_ = r; }

 private:
  void check(const char* name, double v) {
    const std::optional<Range> r = std::exchange(range_, std::nullopt);
    if (!r || r->contains(v)) return;
    std::string key;
    for (const std::string& p : path_) key += p + ".";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    throw UsageError(key + name + ": " + buf + " is out of range; accepted: " + describe(*r));
  }
  std::vector<std::string> path_;
  std::optional<Range> range_;
};

}  // namespace

std::string dump_options_yaml(VisitableOptions options) {
  YamlDumper d;
  options.visit(d);
  return d.str();
}

void load_options_yaml(std::string_view yaml, const std::string& source_name, VisitableOptions options) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, e.mark.line + 1, "", "not valid YAML: " + e.msg);
  }
  if (!root.IsNull() && !root.IsMap())
    throw InputError(source_name, root.Mark().line + 1, "", "expected a mapping of option sections at the top");
  YamlLoader loader(root, source_name);
  try {
    options.visit(loader);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, e.mark.line + 1, "", e.msg);
  }
  loader.check_all_used();
}

void check_option_ranges(VisitableOptions options) {
  RangeChecker c;
  options.visit(c);
}

void load_options_file(const std::string& path, VisitableOptions options) {
  load_options_yaml(read_file(path), path, options);
}

}  // namespace df
