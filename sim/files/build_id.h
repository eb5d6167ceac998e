// Which build of the testbed is running: the GNU build ID the linker puts in the executable (a
// SHA-1 of what it linked, `-Wl,--build-id=sha1`), in hex. A run records it in its summary.json
// (`testbed_build`), so that `batch --resume` and `--reuse` keep only runs this very build made:
// a run of the same scenario by a testbed built from other code is another experiment. Two
// builds of the same commit in one checkout with one compiler are the same bytes, and so the
// same build; a clone elsewhere (its paths are in the executable) is another.
#pragma once

#include <string>

namespace sim {

// The running executable's build ID; where it has none (linked without one), the digest of its
// file's bytes instead (digest.h). Read once; the same in every process forked from this one.
const std::string& ThisBuild();

}  // namespace sim
