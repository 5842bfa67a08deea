#pragma once
// vs11 library identity; the front end, transpiler and interpreter live beside it.
namespace vs11 {
const char* libraryVersion();
}
