#include "vs11/version.hpp"

namespace vs11 {
const char* libraryVersion() { return "0.1.0"; }
}  // namespace vs11
