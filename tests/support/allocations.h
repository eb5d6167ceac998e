// Counting heap allocations from tests: every allocation between the start and the stop, by
// malloc and its kin (Eigen's matrices call malloc; operator new does too). A test binary that
// uses it links tests/support/allocations.cpp, which replaces glibc's malloc with one that counts
// and forwards, or under AddressSanitizer (which replaces malloc itself) installs its hook.
#pragma once

namespace testing_support {

void StartCountingAllocations();
// the allocations since StartCountingAllocations (any thread's)
long StopCountingAllocations();

}  // namespace testing_support
