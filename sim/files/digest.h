// A file's content by a short name: FNV-1a (64 bits) of its bytes, as 16 hex digits. What a
// rendered sequence records of the run it is of (its scenario.yaml), so that a reader can tell
// frames of that scenario from frames an earlier run of another one left in the same place. Not
// a cryptographic hash: it tells apart what the testbed wrote, it does not withstand forgery.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace sim {

uint64_t Fnv1a64(std::string_view bytes);
std::string ContentDigest(std::string_view bytes);  // Fnv1a64 in 16 hex digits

}  // namespace sim
