// Strict reading of YAML mappings, for scenarios: every key read is recorded, and Finish()
// refuses the others (with a "did you mean") and any key written twice. Every value read (or
// defaulted) is written to a `resolved` tree, so a run's output records exactly what ran, and
// every key's line is kept for later messages.
//
// A message is "file:line: 'key.path': what was expected".
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "controller/parameter_error.h"

namespace sim {

class MapReader {
 public:
  // `lines` (may be null) collects key path -> line for every key read; `overrides` (may be
  // null) are the key paths a --set replaced: a message about them names the option, not a line;
  // `unknown` (may be null) collects the messages about unknown keys, for the caller to give all
  // at once (else Finish throws the first)
  MapReader(const std::string& file, YAML::Node node, std::string path, YAML::Node resolved,
            std::map<std::string, int>* lines, const std::vector<std::string>* overrides = nullptr,
            std::vector<std::string>* unknown = nullptr);

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const;
  std::string Path(const std::string& key) const;

  bool Has(const std::string& key) const { return node_ && node_.IsMap() && node_[key]; }
  // whether a --set or a profile gave `key` or a key below it
  bool Overridden(const std::string& key) const;
  YAML::Node At(const std::string& key) const { return Has(key) ? node_[key] : node_; }
  // the node of a dotted key below this map (the map itself where the path ends early)
  YAML::Node AtPath(const std::string& dotted) const;
  YAML::Node Raw(const std::string& key);

  template <typename T>
  T Get(const std::string& key, const T& fallback);
  template <typename T>
  T Require(const std::string& key) {
    if (!Has(key)) Fail(node_, key, "required key is missing" + LookAlike(key));
    return Get<T>(key, T{});
  }
  // where `key` is missing, the map's unread key written like it ("; the scenario has 'task'
  // (line 2): a misspelling?"), or ""; a key so named is not named again as unknown
  std::string LookAlike(const std::string& key);
  // a key this map may hold that this reading of it does not read (the path the scenario does not
  // take): offered among the known keys, not refused as unknown
  void AlsoKnown(const std::string& key) { used_.insert(key); }
  double Number(const std::string& key, double fallback);  // any finite number
  // a vector of 3 numbers
  Eigen::Vector3d Vector3(const std::string& key, const Eigen::Vector3d& fallback);
  // one number per joint, or one number for all n; `scale` converts the unit (deg to rad). A
  // list of another length than n is refused here, naming the robot (SetRobot); an empty one
  // only where the fallback is empty too (for those keys it means none)
  Eigen::VectorXd PerJoint(const std::string& key, const Eigen::VectorXd& fallback, int n,
                           double scale = 1.0);

  MapReader Child(const std::string& key);  // (knows the robot this one knows)
  // the robot's file name, for messages about per-joint lists (its joint count is theirs)
  void SetRobot(const std::string& urdf_name) { robot_ = urdf_name; }
  const std::string& robot() const { return robot_; }
  void Finish() const;  // refuses unknown and duplicated keys
  std::vector<std::string>* unknown() const { return unknown_; }

  // Runs `check`; a controller::ParameterError it throws becomes this file's message at its key,
  // or, for a rule between keys, at the one of them a --set or a profile gave if its own was not.
  template <typename F>
  void Check(F&& check) const {
    try {
      check();
    } catch (const controller::ParameterError& e) {
      const std::string key = Blamed(e);
      Fail(AtPath(key), key, WithValue(AtPath(key), e.what()));
    }
  }

  // replaces what the resolved scenario records for `key`
  template <typename T>
  void Record(const std::string& key, const T& value) {
    resolved_[key] = value;
  }

 private:
  template <typename T>
  T Convert(const YAML::Node& n, const std::string& key) const;
  std::string Blamed(const controller::ParameterError& e) const;
  // a value's error with the value it got, where the message does not already show it
  static std::string WithValue(const YAML::Node& value, const std::string& what);
  void Note(const std::string& key);

  std::string file_;
  YAML::Node node_;
  std::string path_;
  YAML::Node resolved_;
  std::map<std::string, int>* lines_;
  const std::vector<std::string>* overrides_;
  std::vector<std::string>* unknown_;
  std::set<std::string> used_;
  std::set<std::string> named_;  // keys LookAlike named as a missing one's misspelling
  std::string robot_;
};

// The start of a message about `key`: "file:line: 'key': ", or "file: --set 'a.b': " when a
// --set gave it (overrides: the paths the --set options replaced, each with its origin as
// SplitOrigin reads it; may be null).
std::string Locate(const std::string& file, const std::string& key, int mark_line,
                   const std::vector<std::string>* overrides);

// The edit distance of two words (insertions, deletions, substitutions): a misspelling's
// "did you mean".
int EditDistance(const std::string& a, const std::string& b);

// A node as YAML text on one line ("[0, 45, 0]", "own_model", "{a: 1}").
std::string FlowText(const YAML::Node& node);
// The same, to be read again as the value it is (a profile's or a sweep file's value, passed on
// as a --set is): a scalar its file quotes keeps its quotes where without them it would read as
// a number, a truth value or nothing ("60" stays "60", which a number's key refuses as text;
// "own_model" is own_model). yaml-cpp's emitter writes such text plain.
std::string SourceText(const YAML::Node& node);

// A number in the shortest text that reads back to the same double (17.3, 29.97, 30): how the
// resolved scenario records numbers, and the runs' command lines pass them.
std::string Shortest(double v);

// An assignment may say where it came from: "<origin>\t<key.path=value>" (a profile's, e.g.
// "profile realistic.yaml:11, group 'latency'"); without one it is a --set. Messages name the
// origin.
std::pair<std::string, std::string> SplitOrigin(const std::string& assignment);

// a key path's parts ("tasks.01.Cd": tasks, 1, Cd), an index without its leading zeros, as an
// override takes it
std::vector<std::string> KeyPathParts(const std::string& path);

// applies "a.b.0.c=value" (value in YAML) to the tree, creating absent keys; returns the path.
// An index into a list the tree lacks is refused, with a hint to give the whole list; `lists`,
// where given, are the top-level keys that may hold one: any other top-level key the tree lacks
// is created as a mapping, for the reader to name as an unknown key
void ApplyOverride(YAML::Node root, const std::string& file, const std::string& assignment,
                   std::string* path = nullptr, const std::vector<std::string>& lists = {});

// The keys of a mapping, refused if one is written twice ("file:line: 'key': written twice").
void CheckUniqueKeys(const YAML::Node& map, const std::string& file, const std::string& path,
                     const std::vector<std::string>* overrides = nullptr);

}  // namespace sim
