#pragma once
// Every tunable of dfslam lives in an options struct of its module, with its default and a short
// doc string (DESIGN.md section 3). Each struct lists its fields once, in `visit`, and that single
// list drives YAML loading, `dfslam config --dump` and validation (src/io/config_file.h), so a
// default is never written twice.
//
//   struct PyramidOptions {
//     int levels = 4;
//     void visit(OptionsVisitor& v) { v.field("levels", levels, "pyramid levels", Range::between(1, 16)); }
//   };
//
// A number may carry its documented range: the YAML loader refuses a value outside it (file, line
// and key in the message) and `config --dump` shows it. This header stays light (it is included
// by every options struct): no formatting, no containers.
#include <limits>
#include <string>

namespace df {

/// The largest thread count any option accepts: more is a typo, and would only oversubscribe.
inline constexpr int kMaxThreads = 256;

/// A closed or half-open interval of numbers an option accepts.
struct Range {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double min = -kInf, max = kInf;
  bool min_open = false, max_open = false;  ///< (min, ...) / (..., max) instead of [min, ...] / [..., max]

  static constexpr Range at_least(double lo) { return {lo, kInf, false, false}; }
  static constexpr Range above(double lo) { return {lo, kInf, true, false}; }  ///< > lo
  static constexpr Range between(double lo, double hi) { return {lo, hi, false, false}; }
  /// (lo, hi]
  static constexpr Range above_up_to(double lo, double hi) { return {lo, hi, true, false}; }
  /// (lo, hi)
  static constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static constexpr Range probability() { return between(0, 1); }
  static constexpr Range threads() { return between(1, kMaxThreads); }

  constexpr bool contains(double v) const {
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
};

class OptionsVisitor {
 public:
  virtual ~OptionsVisitor() = default;
  virtual void field(const char* name, bool& value, const char* doc) = 0;
  virtual void field(const char* name, int& value, const char* doc) = 0;
  virtual void field(const char* name, double& value, const char* doc) = 0;
  virtual void field(const char* name, std::string& value, const char* doc) = 0;

  /// A number with its accepted range: announced to the visitor (range()), then visited as usual.
  void field(const char* name, int& value, const char* doc, const Range& r) {
    range(name, r);
    field(name, value, doc);
  }
  void field(const char* name, double& value, const char* doc, const Range& r) {
    range(name, r);
    field(name, value, doc);
  }

  /// A nested options struct, written as a YAML mapping under `name`.
  template <typename Options>
  void section(const char* name, Options& options, const char* doc) {
    begin_section(name, doc);
    options.visit(*this);
    end_section();
  }

 protected:
  virtual void begin_section(const char* name, const char* doc) = 0;
  virtual void end_section() = 0;
  /// Called right before the field `name` when it has a range; visitors that check or show ranges
  /// keep it for that field. The default ignores it.
  virtual void range(const char* /*name*/, const Range& /*r*/) {}
};

}  // namespace df
