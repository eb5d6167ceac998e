#include "sim/experiment/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "sim/experiment/scenario.h"

namespace sim {
namespace {

template <typename T>
const char* TypeName() {
  if constexpr (std::is_same_v<T, double>) return "a number";
  if constexpr (std::is_same_v<T, int>) return "an integer";
  if constexpr (std::is_same_v<T, uint64_t>) return "a non-negative integer";
  if constexpr (std::is_same_v<T, bool>) return "true or false (or yes, no, on, off)";
  if constexpr (std::is_same_v<T, std::string>) return "a string";
  return "a list of numbers";
}

// How a value read is recorded: numbers in their shortest text that reads back to the same
// double (17.3, not 17.300000000000001), lists of numbers on one line.
template <typename T>
YAML::Node Recorded(const T& value) {
  return YAML::Node(value);
}

template <>
YAML::Node Recorded<double>(const double& value) {
  return YAML::Node(Shortest(value));
}

template <>
YAML::Node Recorded<std::vector<double>>(const std::vector<double>& value) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (double v : value) list.push_back(Shortest(v));
  list.SetStyle(YAML::EmitterStyle::Flow);
  return list;
}

// digits (as many as an index of any list can have: longer ones are no index, not an overflow)
bool IsIndex(const std::string& s) {
  return !s.empty() && s.size() <= 9 &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

}  // namespace

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string FlowText(const YAML::Node& node) {
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

namespace {

// whether `text` written plain reads as something other than that text
bool PlainIsNotText(const std::string& text) {
  YAML::Node plain;
  try {
    plain = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return true;
  }
  double number;
  bool truth;
  return !plain.IsScalar() || plain.Scalar() != text ||
         YAML::convert<double>::decode(plain, number) || YAML::convert<bool>::decode(plain, truth);
}

void EmitSource(YAML::Emitter& e, const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence:
      e << YAML::BeginSeq;
      for (const YAML::Node& item : node) EmitSource(e, item);
      e << YAML::EndSeq;
      break;
    case YAML::NodeType::Map:
      e << YAML::BeginMap;
      for (const auto& kv : node) {
        e << YAML::Key << kv.first << YAML::Value;
        EmitSource(e, kv.second);
      }
      e << YAML::EndMap;
      break;
    case YAML::NodeType::Scalar:
      if (node.Tag() == "!" && PlainIsNotText(node.Scalar())) {
        e << YAML::DoubleQuoted << node.Scalar();
      } else {
        e << node;
      }
      break;
    default:
      e << node;
  }
}

}  // namespace

std::string SourceText(const YAML::Node& node) {
  YAML::Emitter e;
  e << YAML::Flow;
  EmitSource(e, node);
  return e.c_str();
}

std::string Shortest(double v) {
  char text[32];
  const auto r = std::to_chars(text, text + sizeof(text), v);
  return std::string(text, r.ptr);
}

std::vector<std::string> KeyPathParts(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');)
    parts.push_back(IsIndex(part) ? std::to_string(std::stoul(part)) : part);
  return parts;
}

std::pair<std::string, std::string> SplitOrigin(const std::string& assignment) {
  const size_t tab = assignment.find('\t');
  if (tab == std::string::npos) return {"--set", assignment};
  return {assignment.substr(0, tab), assignment.substr(tab + 1)};
}

std::string Locate(const std::string& file, const std::string& key, int mark_line,
                   const std::vector<std::string>* overrides) {
  for (const std::string& entry : overrides ? *overrides : std::vector<std::string>{}) {
    const auto [origin, set] = SplitOrigin(entry);
    if (key == set) return file + ": " + origin + " '" + set + "': ";
    if (key.rfind(set + ".", 0) == 0)
      return file + ": " + origin + " '" + set + "': '" + key + "': ";
    // (a key the file does not have, made by the option that sets a key below it)
    if (mark_line < 0 && set.rfind(key + ".", 0) == 0)
      return file + ": " + origin + " '" + set + "': '" + key + "': ";
  }
  return (mark_line >= 0 ? file + ":" + std::to_string(mark_line + 1) : file) + ": " +
         (key.empty() ? "" : "'" + key + "': ");
}

bool MapReader::Overridden(const std::string& key) const {
  const std::string path = Path(key);
  for (const std::string& entry : overrides_ ? *overrides_ : std::vector<std::string>{}) {
    const std::string set = SplitOrigin(entry).second;
    if (set == path || set.rfind(path + ".", 0) == 0) return true;
  }
  return false;
}

std::string MapReader::Blamed(const controller::ParameterError& e) const {
  if (Overridden(e.key())) return e.key();
  for (const std::string& other : e.with()) {
    if (Overridden(other)) return other;
  }
  return e.key();
}

std::string MapReader::WithValue(const YAML::Node& value, const std::string& what) {
  if (!value || !(value.IsScalar() || value.IsSequence())) return what;
  for (const YAML::Node& item : value) {
    if (!item.IsScalar()) return what;  // (a list of mappings, the tasks: the file shows it)
  }
  const std::string text = FlowText(value);
  // (a long list is in the file, a line away; a message that shows it needs it no more: "(60",
  // "got 60", "of 60 N")
  if (text.empty() || text.size() > 80 || text.find('\n') != std::string::npos ||
      what.find("(" + text) != std::string::npos || what.find("got ") != std::string::npos ||
      what.find(" " + text + " ") != std::string::npos) {
    return what;
  }
  return what + ", got " + text;
}

MapReader::MapReader(const std::string& file, YAML::Node node, std::string path,
                     YAML::Node resolved, std::map<std::string, int>* lines,
                     const std::vector<std::string>* overrides, std::vector<std::string>* unknown)
    : file_(file),
      node_(node),
      path_(std::move(path)),
      resolved_(resolved),
      lines_(lines),
      overrides_(overrides),
      unknown_(unknown) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) Fail(node_, "", "expected a mapping");
}

void MapReader::Fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
  const std::string full = Path(key);
  const YAML::Node& node = at ? at : node_;
  throw ScenarioError(Locate(file_, full, node ? node.Mark().line : -1, overrides_) + what);
}

std::string MapReader::Path(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

YAML::Node MapReader::AtPath(const std::string& dotted) const {
  YAML::Node n = node_;
  std::stringstream parts(dotted);
  for (std::string part; std::getline(parts, part, '.');) {
    YAML::Node next;
    if (n && n.IsMap() && n[part]) next.reset(n[part]);
    if (n && n.IsSequence() && IsIndex(part) && std::stoul(part) < n.size())
      next.reset(n[std::stoul(part)]);
    if (!next) break;
    n.reset(next);
  }
  return n;
}

std::string MapReader::LookAlike(const std::string& key) {
  if (!node_ || !node_.IsMap()) return "";
  for (const auto& kv : node_) {
    const std::string other = kv.first.as<std::string>("");
    if (other.empty() || used_.count(other) || EditDistance(key, other) >= 3) continue;
    named_.insert(other);
    const int line = kv.first.Mark().line;  // (-1: a key a --set made)
    return "; the scenario has '" + Path(other) + "'" +
           (line >= 0 ? " (line " + std::to_string(line + 1) + ")" : "") + ": a misspelling?";
  }
  return "";
}

void MapReader::Note(const std::string& key) {
  used_.insert(key);
  if (lines_ != nullptr && Has(key) && node_[key].Mark().line >= 0) {
    (*lines_)[Path(key)] = node_[key].Mark().line + 1;
  }
}

YAML::Node MapReader::Raw(const std::string& key) {
  Note(key);
  return Has(key) ? node_[key] : YAML::Node();
}

template <typename T>
T MapReader::Convert(const YAML::Node& n, const std::string& key) const {
  // a number or a truth value in quotes is text (YAML's tag "!": a scalar not plain), in a
  // scenario file, a --set value, a profile's or a sweep file's (passed on by SourceText, which
  // keeps such quotes)
  auto refuse_quoted = [&](const YAML::Node& scalar) {
    if (scalar.IsScalar() && scalar.Tag() == "!") {
      Fail(scalar, key,
           std::string("expected ") + TypeName<T>() + ", got \"" + scalar.Scalar() +
               "\" in quotes, which YAML reads as text: write it without the quotes");
    }
  };
  try {
    if constexpr (std::is_same_v<T, std::vector<double>>) {
      if (!n.IsSequence()) Fail(n, key, "expected a list of numbers");
      for (const YAML::Node& item : n) refuse_quoted(item);
    } else {
      if (!n.IsScalar()) Fail(n, key, std::string("expected ") + TypeName<T>());
      if constexpr (!std::is_same_v<T, std::string>) refuse_quoted(n);
    }
    return n.as<T>();
  } catch (const YAML::Exception&) {
    Fail(n, key, std::string("expected ") + TypeName<T>() + ", got '" + FlowText(n) + "'");
  }
}

template <typename T>
T MapReader::Get(const std::string& key, const T& fallback) {
  Note(key);
  T value = fallback;
  if (Has(key)) value = Convert<T>(node_[key], key);
  resolved_[key] = Recorded(value);
  return value;
}

template double MapReader::Get<double>(const std::string&, const double&);
template int MapReader::Get<int>(const std::string&, const int&);
template uint64_t MapReader::Get<uint64_t>(const std::string&, const uint64_t&);
template bool MapReader::Get<bool>(const std::string&, const bool&);
template std::string MapReader::Get<std::string>(const std::string&, const std::string&);
template std::vector<double> MapReader::Get<std::vector<double>>(const std::string&,
                                                                 const std::vector<double>&);

double MapReader::Number(const std::string& key, double fallback) {
  const double v = Get<double>(key, fallback);
  if (!std::isfinite(v)) Fail(At(key), key, "expected a finite number");
  return v;
}

Eigen::Vector3d MapReader::Vector3(const std::string& key, const Eigen::Vector3d& fallback) {
  const std::vector<double> v =
      Get<std::vector<double>>(key, {fallback.x(), fallback.y(), fallback.z()});
  if (v.size() != 3 ||
      !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) {
    Fail(At(key), key, "expected a list of 3 numbers");
  }
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::VectorXd MapReader::PerJoint(const std::string& key, const Eigen::VectorXd& fallback, int n,
                                    double scale) {
  if (!Has(key)) {
    Get<std::vector<double>>(
        key, std::vector<double>(fallback.data(), fallback.data() + fallback.size()));
    return fallback;
  }
  std::vector<double> values;
  if (At(key).IsScalar()) {
    values.assign(n, Get<double>(key, 0.0));
  } else {
    values = Get<std::vector<double>>(key, {});
  }
  if (static_cast<int>(values.size()) != n && !(values.empty() && fallback.size() == 0)) {
    Fail(At(key), key,
         "expected " + std::to_string(n) + " numbers (one per joint" +
             (robot_.empty() ? "" : " of " + robot_) + ") or one number; got " +
             std::to_string(values.size()));
  }
  return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())) *
         scale;
}

MapReader MapReader::Child(const std::string& key) {
  Note(key);
  YAML::Node sub = resolved_[key];
  if (!sub.IsMap()) sub = YAML::Node(YAML::NodeType::Map);
  resolved_[key] = sub;
  MapReader child(file_, Has(key) ? node_[key] : YAML::Node(), Path(key), resolved_[key], lines_,
                  overrides_, unknown_);
  child.SetRobot(robot_);
  return child;
}

void CheckUniqueKeys(const YAML::Node& map, const std::string& file, const std::string& path,
                     const std::vector<std::string>* overrides) {
  std::map<std::string, int> seen;  // key -> line
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) {
      throw ScenarioError(Locate(file, path, kv.first.Mark().line, overrides) +
                          "a key must be a plain name, not a list or a mapping");
    }
    const std::string key = kv.first.as<std::string>();
    const std::string full = path.empty() ? key : path + "." + key;
    if (auto first = seen.find(key); first != seen.end()) {
      throw ScenarioError(Locate(file, full, kv.first.Mark().line, overrides) +
                          "written twice (first at line " + std::to_string(first->second) +
                          "); a key may appear once");
    }
    seen[key] = kv.first.Mark().line + 1;
  }
}

void MapReader::Finish() const {
  if (!node_ || !node_.IsMap()) return;
  CheckUniqueKeys(node_, file_, path_, overrides_);
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (used_.count(key) || named_.count(key)) continue;  // (named as a misspelling already)
    std::string best;
    int best_distance = 3;
    for (const std::string& known : used_) {
      const int d = EditDistance(key, known);
      if (d < best_distance) best = known, best_distance = d;
    }
    // else a key written without its unit (observer_gain for observer_gain_per_s)
    if (best.empty()) {
      const auto unit = std::find_if(used_.begin(), used_.end(), [&key](const std::string& k) {
        return k.rfind(key + "_", 0) == 0;
      });
      if (unit != used_.end()) best = *unit;
    }
    std::string what = "unknown key";
    if (!best.empty()) what += " (did you mean '" + Path(best) + "'?)";
    what += "; known keys here: ";
    bool first = true;
    for (const std::string& known : used_) what += (first ? "" : ", ") + known, first = false;
    const std::string message = Locate(file_, Path(key), kv.first.Mark().line, overrides_) + what;
    if (unknown_ == nullptr) throw ScenarioError(message);
    unknown_->push_back(message);
  }
}

void ApplyOverride(YAML::Node root, const std::string& file, const std::string& entry,
                   std::string* path_out, const std::vector<std::string>& lists) {
  const auto [origin, assignment] = SplitOrigin(entry);
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError(file + ": " + origin + " '" + assignment + "': expected key.path=value");
  }
  const std::string path = assignment.substr(0, eq);
  if (path_out != nullptr) *path_out = path;
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file + ": " + origin + " '" + path +
                        "': the value is not valid YAML: " + e.msg);
  }
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);

  // walk down, creating maps for keys that are absent (the strict reader rejects unknown ones)
  YAML::Node parent = root;
  for (size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    if (parent.IsSequence()) {
      if (!IsIndex(parts[i]) || std::stoul(parts[i]) >= parent.size()) {
        throw ScenarioError(file + ": " + origin + " '" + path + "': '" + parts[i] +
                            "' is not an index of the list (0 to " +
                            std::to_string(parent.size() ? parent.size() - 1 : 0) + ")");
      }
      if (last) {
        parent[std::stoul(parts[i])] = value;
        return;
      }
      parent.reset(parent[std::stoul(parts[i])]);
    } else {
      if (last) {
        parent[parts[i]] = value;
        return;
      }
      if (!parent[parts[i]]) {
        // an index into a list the scenario does not have (its pushes, its hands): the list
        // would be made a mapping, and refused as "expected a list" with no word of this option.
        // At the top, a key that is not one of `lists` is made a mapping: the reader names it
        // an unknown key (pushs.0.start_s: did you mean 'pushes'?), or a key unknown inside it
        const bool top_other = i == 0 && !lists.empty() &&
                               std::find(lists.begin(), lists.end(), parts[0]) == lists.end();
        if (IsIndex(parts[i + 1]) && !top_other) {
          std::string list = parts[0];
          for (size_t k = 1; k <= i; ++k) list += "." + parts[k];
          std::string message = file + ": " + origin + " '" + path +
                                "': the scenario has no list '" + list +
                                "' to index: give it whole ('" + list + "=[...]')";
          // a list it has here by a name close to this one: maybe a misspelling
          std::string near;
          for (int best = 3; const auto& kv : parent) {
            const std::string other = kv.first.as<std::string>();
            const int d = EditDistance(parts[i], other);
            if (kv.second.IsSequence() && d < best) best = d, near = other;
          }
          if (!near.empty()) {
            message += "; it has the list '" + near + "': a misspelling ('" +
                       list.substr(0, list.size() - parts[i].size()) + near +
                       path.substr(list.size()) + "')?";
          }
          throw ScenarioError(message);
        }
        parent[parts[i]] = YAML::Node(YAML::NodeType::Map);
      }
      parent.reset(parent[parts[i]]);
    }
  }
}

}  // namespace sim
