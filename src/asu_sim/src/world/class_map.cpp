#include "asu_sim/class_map.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <fstream>
#include <set>
#include <utility>

namespace asu::sim {

namespace {

char Lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

// "file:line: message" with yaml-cpp's 0-based line made 1-based.
Status ErrorAt(const std::string& path, const YAML::Mark& mark, const std::string& message) {
  if (mark.is_null()) return Status::Error(path + ": " + message);
  return Status::Error(path + ":" + std::to_string(mark.line + 1) + ": " + message);
}

// Only the listed keys may appear in a mapping.
Status CheckKeys(const std::string& path, const YAML::Node& node,
                 const std::set<std::string>& allowed, const std::string& where) {
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("<non-scalar>");
    if (!allowed.count(key)) {
      return ErrorAt(path, kv.first.Mark(), "unknown key '" + key + "' in " + where);
    }
  }
  return Status::Ok();
}

Status ScalarField(const std::string& path, const YAML::Node& parent, const std::string& key,
                   const std::string& where, std::string* value) {
  const YAML::Node node = parent[key];
  if (!node) return ErrorAt(path, parent.Mark(), "missing '" + key + "' in " + where);
  if (!node.IsScalar()) return ErrorAt(path, node.Mark(), "'" + key + "' must be a scalar");
  *value = node.Scalar();
  return Status::Ok();
}

// An object class by catalog name; "unlabeled" is the void label, never an object's class.
Status ParseClass(const std::string& path, const YAML::Node& node, const std::string& name,
                  ClassId* id) {
  if (!ClassIdFromName(name, id)) {
    return ErrorAt(path, node.Mark(), "unknown class '" + name + "'");
  }
  if (*id == ToId(SemanticClass::kUnlabeled)) {
    return ErrorAt(path, node.Mark(), "'unlabeled' is not an object class");
  }
  return Status::Ok();
}

Status ParseRoot(const std::string& path, const YAML::Node& root, ClassMap* map) {
  if (!root.IsMap()) return ErrorAt(path, root.Mark(), "the class map must be a YAML mapping");
  Status s = CheckKeys(path, root, {"version", "default", "rules"}, "the class map");
  if (!s) return s;

  std::string version;
  if (!(s = ScalarField(path, root, "version", "the class map", &version))) return s;
  if (version != "1") {
    return ErrorAt(path, root["version"].Mark(),
                   "unsupported version '" + version + "' (expected 1)");
  }

  std::string default_name;
  if (!(s = ScalarField(path, root, "default", "the class map", &default_name))) return s;
  if (default_name == "skip") {
    map->setDefault(true, ToId(SemanticClass::kOtherFurniture));
  } else {
    ClassId id = 0;
    if (!(s = ParseClass(path, root["default"], default_name, &id))) return s;
    map->setDefault(false, id);
  }

  const YAML::Node rules = root["rules"];
  if (!rules) return ErrorAt(path, root.Mark(), "missing 'rules' in the class map");
  if (!rules.IsSequence()) return ErrorAt(path, rules.Mark(), "'rules' must be a list");
  for (const YAML::Node& rule : rules) {
    if (!rule.IsMap()) {
      return ErrorAt(path, rule.Mark(), "a rule must be {pattern: ..., class: ...}");
    }
    if (!(s = CheckKeys(path, rule, {"pattern", "class"}, "a rule"))) return s;
    std::string pattern, class_name;
    if (!(s = ScalarField(path, rule, "pattern", "a rule", &pattern))) return s;
    if (pattern.empty()) return ErrorAt(path, rule["pattern"].Mark(), "empty pattern");
    if (!(s = ScalarField(path, rule, "class", "a rule", &class_name))) return s;
    ClassId id = 0;
    if (!(s = ParseClass(path, rule["class"], class_name, &id))) return s;
    map->addRule(pattern, id);
  }
  return Status::Ok();
}

}  // namespace

bool GlobMatch(const std::string& pattern, const std::string& text) {
  // Greedy match with one backtrack point: the last '*' seen and where it started matching.
  std::size_t p = 0, t = 0;
  std::size_t star = std::string::npos, star_text = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || Lower(pattern[p]) == Lower(text[t]))) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      star_text = t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++star_text;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

bool ClassMap::matchRule(const std::string& model_name, ClassId* class_id) const {
  for (const Rule& rule : rules_) {
    if (GlobMatch(rule.pattern, model_name)) {
      *class_id = rule.class_id;
      return true;
    }
  }
  return false;
}

bool ClassMap::classify(const std::string& model_name, ClassId* class_id) const {
  if (matchRule(model_name, class_id)) return true;
  if (default_skip_) return false;
  *class_id = default_class_;
  return true;
}

Status ClassMap::Load(const std::string& path, ClassMap* map) {
  std::ifstream probe(path);
  if (!probe) return Status::Error(path + ": cannot open class map");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return ErrorAt(path, e.mark, "YAML syntax error: " + e.msg);
  }
  ClassMap parsed;
  try {
    const Status s = ParseRoot(path, root, &parsed);
    if (!s) return s;
  } catch (const YAML::Exception& e) {
    return ErrorAt(path, e.mark, e.msg);
  }
  *map = std::move(parsed);
  return Status::Ok();
}

}  // namespace asu::sim
