// Maps model names to classes with ordered patterns (first match wins), read from a YAML file:
//   version: 1
//   default: other_furniture     # class for names no pattern matches; "skip" to leave them out
//   rules:
//     - {pattern: "*Chair*", class: chair}
//     - {pattern: "*Bookshelf*", class: bookshelf}
// Patterns are shell globs (*, ?), matched case-insensitively. Class names are those of the
// asu_core catalog (ClassIdFromName); "unlabeled" is not an object class and is rejected.
// All three keys are required and no other key is accepted, so a typo is an error, not a
// silently ignored line.
#pragma once

#include <string>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/status.h"

namespace asu::sim {

class ClassMap {
 public:
  struct Rule {
    std::string pattern;
    ClassId class_id;
  };
  // Errors name the file and the 1-based line. On error *map is left unchanged.
  static Status Load(const std::string& path, ClassMap* map);
  void addRule(const std::string& pattern, ClassId class_id) {
    rules_.push_back({pattern, class_id});
  }
  void setDefault(bool skip, ClassId class_id) {
    default_skip_ = skip;
    default_class_ = class_id;
  }
  // False when the name matches no rule and the default is "skip".
  bool classify(const std::string& model_name, ClassId* class_id) const;
  // True only when a rule (not the default) matches; lets a caller try several names of one
  // model (instance name, model name, URI name) before falling back to the default.
  bool matchRule(const std::string& model_name, ClassId* class_id) const;
  bool defaultSkip() const { return default_skip_; }
  ClassId defaultClass() const { return default_class_; }
  const std::vector<Rule>& rules() const { return rules_; }

 private:
  std::vector<Rule> rules_;
  bool default_skip_ = false;
  ClassId default_class_ = 16;  // other_furniture
};

bool GlobMatch(const std::string& pattern, const std::string& text);  // case-insensitive

}  // namespace asu::sim
