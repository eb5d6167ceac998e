#include "sim/app/sweep.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "sim/experiment/scenario.h"
#include "sim/experiment/yaml_reader.h"

namespace sim {

SweepParameter ParseSweep(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw ScenarioError("--sweep '" + text + "': expected key.path=value1,value2,...");
  }
  SweepParameter p;
  p.key = text.substr(0, eq);
  std::string current;
  int depth = 0;
  for (char c : text.substr(eq + 1)) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      p.values.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  p.values.push_back(current);
  for (const std::string& v : p.values) {
    if (v.empty()) throw ScenarioError("--sweep '" + text + "': an empty value");
  }
  p.origins.assign(p.values.size(), "--sweep");
  return p;
}

std::string SweepParameter::OriginOf(const std::string& v) const {
  const auto at = std::find(values.begin(), values.end(), v);
  const size_t i = static_cast<size_t>(at - values.begin());
  return (i < origins.size() ? origins[i] : std::string("--sweep")) + ", its value " + v + " of";
}

std::vector<SweepParameter> ReadSweepFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open the sweep file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseSweepFile(text.str(), path);
}

std::vector<SweepParameter> ParseSweepFile(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ": cannot read the sweep file: " + e.msg);
  }
  if (!root.IsMap() || root.size() == 0)  // ({} would run a batch that sweeps nothing)
    throw ScenarioError(path + ": expected a mapping of key.path: [values]");
  CheckUniqueKeys(root, path, "");
  std::vector<SweepParameter> sweep;
  for (const auto& kv : root) {
    SweepParameter p;
    p.key = kv.first.as<std::string>();
    if (!kv.second.IsSequence() || kv.second.size() == 0) {
      throw ScenarioError(path + ":" + std::to_string(kv.second.Mark().line + 1) + ": '" + p.key +
                          "': expected a list of values");
    }
    for (const auto& v : kv.second) {
      YAML::Emitter e;
      e << YAML::Flow << v;
      p.values.push_back(e.c_str());
      p.origins.push_back("sweep file " + path + ":" + std::to_string(v.Mark().line + 1));
    }
    sweep.push_back(p);
  }
  return sweep;
}

std::vector<std::vector<std::string>> Grid(const std::vector<SweepParameter>& sweep) {
  std::vector<std::vector<std::string>> points{{}};
  for (const SweepParameter& p : sweep) {
    std::vector<std::vector<std::string>> next;
    for (const auto& point : points) {
      for (const std::string& v : p.values) {
        next.push_back(point);
        next.back().push_back(v);
      }
    }
    points = next;
  }
  return points;
}

YAML::Node RecordedValue(const std::string& value) {
  try {
    return YAML::Load(value);
  } catch (const YAML::Exception&) {
    return YAML::Node(value);  // (a value the scenario's reader took as text)
  }
}

std::string ValueText(const YAML::Node& value) {
  return value.IsScalar() ? value.Scalar() : FlowText(value);
}

}  // namespace sim
