#pragma once
// YAML configuration files for options structs that follow core/options.h: one file holds every
// module's options, each module a mapping. Loading is strict: an unknown key, a wrong type or a
// malformed file or a number outside its declared range (core/options.h Range) is an InputError
// naming the file, the line and the key, so that a typo never
// silently leaves a default in place.
#include <string>
#include <string_view>

#include "core/options.h"

namespace df {

/// A visitable options struct (anything with `void visit(OptionsVisitor&)`), type-erased.
class VisitableOptions {
 public:
  template <typename Options>
  VisitableOptions(Options& o)  // NOLINT: implicit on purpose, call sites pass the struct itself
      : self_(&o), visit_([](void* self, OptionsVisitor& v) { static_cast<Options*>(self)->visit(v); }) {}
  void visit(OptionsVisitor& v) const { visit_(self_, v); }

 private:
  void* self_;
  void (*visit_)(void*, OptionsVisitor&);
};

/// YAML text of every option with its current value, each preceded by its doc string as a comment.
std::string dump_options_yaml(VisitableOptions options);

/// Overrides the options with the values in `yaml`; keys not present keep their values.
/// `source_name` is used in error messages (a file name).
void load_options_yaml(std::string_view yaml, const std::string& source_name, VisitableOptions options);

/// Throws UsageError naming the key when a current value is outside its declared range (for
/// values set in code or on the command line; the loader checks the file's values itself).
void check_option_ranges(VisitableOptions options);

/// As load_options_yaml, reading the file at `path`.
void load_options_file(const std::string& path, VisitableOptions options);

}  // namespace df
