// Profiles: named groups of scenario settings kept in a file of their own, applied to any
// scenario (`--profile FILE` or `--profile FILE:group,group`). scenarios/profiles/realistic.yaml
// holds the real robot's interface, one group per effect with its source; an ablation runs the
// groups one at a time. Format (README, "Profiles"):
//   group:
//     key.path: value     # any scenario key, as --set takes it
// A profile's settings go before the command line's --set options: a key both set is the
// command line's.
#pragma once

#include <string>
#include <vector>

namespace sim {

struct Profile {
  std::string name;                      // "realistic" or "realistic:latency,servo"
  std::string file;                      // the file read
  std::vector<std::string> groups;       // the groups applied, in the file's order
  std::vector<std::string> assignments;  // "key.path=value", as --set takes them
  std::vector<std::string> origins;      // each one's "FILE:LINE, group 'G'", for messages
};

// Reads `spec` (FILE or FILE:group,...). Throws ScenarioError naming the file and what is wrong
// (not a mapping, a group that is not a mapping, a key in two groups, an unknown group).
Profile ReadProfile(const std::string& spec);

// the profile's assignments, then the command line's; a key the command line sets is its own
std::vector<std::string> WithProfile(const Profile& profile,
                                     const std::vector<std::string>& overrides);

}  // namespace sim
