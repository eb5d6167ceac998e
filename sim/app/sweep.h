// Sweeps: a grid of scenario values, from `--sweep key.path=v1,v2,...` options or a sweep file
// (YAML: key.path: [values]); point p of the grid runs with each parameter's p-th combination
// passed as --set.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace sim {

struct SweepParameter {
  std::string key;                  // key.path in the scenario
  std::vector<std::string> values;  // YAML values
  // where each value was given, for messages: "--sweep", or "sweep file <file>:<line>"
  std::vector<std::string> origins;
  // the origin of an assignment of value `v` (sim/experiment/yaml_reader.h: SplitOrigin)
  std::string OriginOf(const std::string& v) const;
};

// "key.path=v1,v2,..." (values split at top-level commas, so "[1, 2],[3, 4]" gives two lists)
SweepParameter ParseSweep(const std::string& text);
// A sweep file: YAML mapping key.path -> list of values (a key written twice is refused).
std::vector<SweepParameter> ReadSweepFile(const std::string& path);
// The same from text; `path` names it in messages.
std::vector<SweepParameter> ParseSweepFile(const std::string& text, const std::string& path);

// A point's value as sweep.yaml records it (a list as a list, a number as a number), and as the
// tables write it (a scalar's text, a list or mapping in flow style: "[0, 45, 0]").
YAML::Node RecordedValue(const std::string& value);
std::string ValueText(const YAML::Node& value);

// The grid: every combination of the parameters' values, the first parameter slowest.
std::vector<std::vector<std::string>> Grid(const std::vector<SweepParameter>& sweep);

}  // namespace sim
