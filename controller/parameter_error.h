// The error a parameter struct throws from its Validate(): the key that is wrong, relative to the
// struct (e.g. "Cd"), and what was expected; a rule between keys also names the others it read
// (`with`), so that the reader can blame the one the user changed. The scenario reader adds the
// file, the line and the key's path (tasks.2.Cd); no other code validates the same rule again,
// but for a per-joint list's length, which the reader checks where it reads it, to name the URDF.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace controller {

// a value as a message writes it: six digits, no trailing zeros (30, 0.25, -320.248, 7.5e+04)
inline std::string MessageNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}

class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string key, const std::string& what, std::vector<std::string> with = {})
      : std::invalid_argument(what), key_(std::move(key)), with_(std::move(with)) {}

  const std::string& key() const { return key_; }
  const std::vector<std::string>& with() const { return with_; }

  // the same error seen from the enclosing section: Within("tasks.2") of "Cd" is "tasks.2.Cd"
  ParameterError Within(const std::string& section) const {
    std::vector<std::string> with;
    for (const std::string& k : with_) with.push_back(section + "." + k);
    return ParameterError(key_.empty() ? section : section + "." + key_, what(), with);
  }

 private:
  std::string key_;
  std::vector<std::string> with_;
};

}  // namespace controller
