#include "sim/experiment/profile.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "sim/experiment/scenario.h"
#include "sim/experiment/yaml_reader.h"

namespace sim {
namespace {

std::string KeyOf(const std::string& assignment) {  // (after its origin, if it has one)
  const std::string set = SplitOrigin(assignment).second;
  return set.substr(0, set.find('='));
}

}  // namespace

Profile ReadProfile(const std::string& spec) {
  // FILE or FILE:group,group (a ':' after the file's last '/')
  const size_t slash = spec.rfind('/');
  const size_t colon = spec.find(':', slash == std::string::npos ? 0 : slash);
  const std::string file = spec.substr(0, colon);
  std::vector<std::string> wanted;
  if (colon != std::string::npos) {
    std::stringstream list(spec.substr(colon + 1));
    for (std::string g; std::getline(list, g, ',');) {
      if (g.empty()) continue;
      if (std::count(wanted.begin(), wanted.end(), g) > 0)
        throw ScenarioError(file + ": --profile '" + spec + "': group '" + g + "' named twice");
      wanted.push_back(g);
    }
    if (wanted.empty())
      throw ScenarioError(file + ": --profile '" + spec + "': no group after ':'");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw ScenarioError(file + ": cannot open the profile file");
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file + ":" + std::to_string(e.mark.line + 1) +
                        ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap() || root.size() == 0) {
    throw ScenarioError(file + ": expected a mapping of groups, each a mapping of key.path: value");
  }
  Profile profile;
  profile.file = file;
  profile.name = std::filesystem::path(file).stem().string() +
                 (colon == std::string::npos ? "" : spec.substr(colon));
  std::vector<std::string> groups;
  std::set<std::string> keys;
  for (const auto& group : root) {
    const std::string name = group.first.as<std::string>();
    const int line = group.first.Mark().line + 1;
    if (std::find(groups.begin(), groups.end(), name) != groups.end()) {
      throw ScenarioError(file + ":" + std::to_string(line) + ": group '" + name +
                          "': written twice");
    }
    groups.push_back(name);
    if (!group.second.IsMap() || group.second.size() == 0) {
      throw ScenarioError(file + ":" + std::to_string(line) + ": group '" + name +
                          "': expected a mapping of key.path: value");
    }
    const bool use = wanted.empty() || std::count(wanted.begin(), wanted.end(), name) > 0;
    for (const auto& setting : group.second) {
      const std::string key = setting.first.as<std::string>();
      if (!keys.insert(key).second) {
        throw ScenarioError(file + ":" + std::to_string(setting.first.Mark().line + 1) + ": '" +
                            key + "': set twice in the profile");
      }
      if (!use) continue;
      profile.assignments.push_back(key + "=" + SourceText(setting.second));
      profile.origins.push_back(file + ":" + std::to_string(setting.first.Mark().line + 1) +
                                ", group '" + name + "'");
    }
    if (use) profile.groups.push_back(name);
  }
  for (const std::string& g : wanted) {
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) {
      std::string known;
      for (const std::string& k : groups) known += (known.empty() ? "" : ", ") + k;
      throw ScenarioError(file + ": --profile '" + spec + "': no group '" + g +
                          "' (the groups: " + known + ")");
    }
  }
  return profile;
}

std::vector<std::string> WithProfile(const Profile& profile,
                                     const std::vector<std::string>& overrides) {
  std::set<std::string> own;
  for (const std::string& o : overrides) own.insert(KeyOf(o));
  std::vector<std::string> out;  // each marked with its origin, for messages (SplitOrigin)
  for (size_t i = 0; i < profile.assignments.size(); ++i) {
    const std::string& a = profile.assignments[i];
    const std::string origin = i < profile.origins.size() ? profile.origins[i] : profile.file;
    if (!own.count(KeyOf(a))) out.push_back("profile " + origin + ":\t" + a);
  }
  out.insert(out.end(), overrides.begin(), overrides.end());
  return out;
}

}  // namespace sim
