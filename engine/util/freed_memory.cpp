#include "engine/util/freed_memory.hpp"

#include <malloc.h>

namespace skinview {

void returnFreedMemoryToSystem() {
  // 0: keep no slack at the heap's top; the return value (whether any memory
  // was released) tells nothing a caller acts on.
  malloc_trim(0);
}

}  // namespace skinview
