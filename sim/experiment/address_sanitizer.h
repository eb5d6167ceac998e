#pragma once

// TESTBED_ASAN is defined where the build runs under AddressSanitizer (GCC defines
// __SANITIZE_ADDRESS__, clang answers __has_feature), and the sanitizer's interface is included.
#if defined(__SANITIZE_ADDRESS__)
#define TESTBED_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TESTBED_ASAN 1
#endif
#endif
#if defined(TESTBED_ASAN)
#include <sanitizer/asan_interface.h>
#endif
