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
  // values split at the commas outside YAML's brackets and quoted scalars: [0, 50, 0] and "a, b"
  // are one (a quote opens a quoted scalar where one begins, not inside a plain one: it's)
  const std::string list = text.substr(eq + 1);
  std::string current;
  int depth = 0;
  char quote = 0;  // the quote a value is in (' or "), or none
  for (size_t i = 0; i < list.size(); ++i) {
    const char c = list[i];
    const bool next_too = i + 1 < list.size() && list[i + 1] == c;
    if (quote != 0) {
      current += c;
      if (quote == '"' && c == '\\' && i + 1 < list.size()) {
        current += list[++i];  // (an escaped character: \" does not end the scalar)
      } else if (c == quote && quote == '\'' && next_too) {
        current += list[++i];  // ('' is a quote)
      } else if (c == quote) {
        quote = 0;
      }
      continue;
    }
    // (after a mapping's ':' only with a space between: a:"b is a plain scalar)
    const size_t last = current.find_last_not_of(' ');
    const bool begins = last == std::string::npos ||
                        std::string("[{,").find(current[last]) != std::string::npos ||
                        (current[last] == ':' && last + 1 < current.size());
    if ((c == '"' || c == '\'') && begins) {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    }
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
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) +
                        ": cannot read the sweep file: malformed YAML: " + e.msg);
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
      p.values.push_back(SourceText(v));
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
