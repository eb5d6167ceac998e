// The sanitizers' options and LeakSanitizer's suppressions, built into every program of a
// sanitized build (-DTESTBED_SANITIZE=ON, -DTESTBED_FUZZ=ON: the testbed, the test suites, the
// fuzzers), so that a test, the testbed it starts and a sanitized program run by hand see the
// same; the environment's ASAN_OPTIONS, LSAN_OPTIONS and UBSAN_OPTIONS override the options they
// name.

// GCC 12's runtime takes a dynamic TLS block (OSMesa's, LLVM's) for glibc 2.19's wherever its
// address happens to lie at that header's size past a page boundary, and LeakSanitizer's tracer
// then faults at exit ("Tracer caught signal 11", google/sanitizers#1322): a rendered run failed
// so under one results path and not under a shorter one, as the heap's layout fell. Without the
// interception of __tls_get_addr the dynamic blocks are not scanned (their pointers are
// OSMesa's, whose allocations are suppressed below).
// A quarantine of 64 MB instead of 256: a freed block stays unreadable for the next 64 MB freed
// (about twenty frames of a rendered run), and a rendered run takes the memory its last frames
// freed instead of new pages (a sanitized rendered run's test 17.4 -> 14.4 s).
extern "C" const char* __asan_default_options() {
  return "intercept_tls_get_addr=0:quarantine_size_mb=64";
}

extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }

extern "C" const char* __lsan_default_suppressions() {
  // Allocations that libraries outside the project keep for the life of the process: Mesa's
  // OSMesa and its LLVM. urdfdom 3.0 (Debian 12) leaks a URDF's tree when its links form a cycle
  // of shared pointers (it lets some cycles through, which the testbed then refuses, or refuses
  // the file itself): found by tests/fuzz/urdf_fuzzer.cpp; a leak in the library on input that is
  // refused, not in the testbed.
  return "leak:libOSMesa.so\n"
         "leak:libLLVM\n"
         "leak:libgallium\n"
         "leak:liburdfdom_model\n";
}
