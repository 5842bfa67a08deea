// One probe of tests/layering/CMakeLists.txt: includes SKINVIEW_PROBE_HEADER
// with the include directories of the one library the probe links, nothing
// else, so that it compiles exactly when that library may include the header.
#include SKINVIEW_PROBE_HEADER
