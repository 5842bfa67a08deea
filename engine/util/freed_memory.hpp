#pragma once
// Memory that the program has freed but malloc still holds.
//
// glibc's malloc keeps freed memory for reuse: in the heap and in every
// thread's arena, and above its dynamic mmap threshold even large buffers
// come from there. A buffer freed between two phases of work (the pixels of
// uploaded textures, the attachments of a finished render) then stays
// resident, although the next phase will not reuse it.

namespace skinview {

// Returns the free pages of every malloc arena to the system (malloc_trim);
// memory still in use is untouched. A pass over the free lists: well under a
// millisecond for skinview's heaps. For the end of a phase that freed much,
// not for a loop.
void returnFreedMemoryToSystem();

}  // namespace skinview
