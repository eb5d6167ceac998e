#include "support/source_paths.h"

namespace testing_support {

const char kSourceDir[] = TESTBED_SOURCE_DIR;
const char kTestbedBinary[] = TESTBED_BINARY;

}  // namespace testing_support
