// Where the checkout and the built testbed are. Set by the build in a source of their own
// (tests/support/source_paths.cpp), so that the test files compile the same from one checkout to
// the next and a compiler cache serves them in another clone (README, "Performance").
#pragma once

namespace testing_support {

extern const char kSourceDir[];      // the repository's root, absolute
extern const char kTestbedBinary[];  // the testbed command this build made, absolute

}  // namespace testing_support
