#pragma once
// The C-style preprocessor Microsoft's assemblers ran before assembling: comments
// (; // /* */), object-like #define with '\' continuation, #undef, #include "file" / <file>,
// #if/#ifdef/#ifndef/#elif/#else/#endif, #error, #warning, #pragma (ignored).
// Bounded whatever the input: every cap below is checked before the memory is used, and each
// refusal is an error naming the file:line at fault and the limit (table in docs/fuzzing.md).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "vs11/diagnostics.hpp"
#include "vs11/include_resolver.hpp"
#include "vs11/token.hpp"

namespace vs11 {

struct PreprocessorOptions {
  std::vector<std::string> includePaths;  // -I directories, searched after the includer's own
  std::vector<std::string> defines;       // -D "NAME" (value 1) or "NAME=VALUE"
  // The limits. A vs_1_1 program has at most 128 instruction slots, 16 dcl and 256 def lines:
  // a few thousand tokens. The token limits leave ten times that; the byte limits allow for
  // long comments.
  unsigned maxIncludeDepth = 32;           // nesting of #include, the main file counting as 1
  std::size_t maxExpandedTokens = 1u << 16;  // total tokens produced by macro expansion
  std::size_t maxExpandedBytes = 1u << 20;   // total text of those tokens (long names count)
  unsigned maxMacroNesting = 256;          // a macro whose body uses a macro whose body ...
  std::size_t maxFileBytes = 1u << 20;     // each file, the main one too
  std::size_t maxTotalBytes = 4u << 20;    // all files read, each inclusion counted again
  unsigned maxIncludes = 64;               // #include openings in one run, repeats counted
  std::size_t maxLineBytes = 1u << 16;     // one logical line, '\' continuations joined
  std::size_t maxTokens = 1u << 16;        // tokens of the preprocessed stream
};

// Preprocesses `text` (registered in `sources` as `fileName`) into a token stream: each
// non-empty active logical line's tokens followed by a Newline token; the stream ends with End.
// Problems are reported to `diags`; the stream is still produced as far as possible.
std::vector<Token> preprocess(const std::string& fileName, std::string_view text,
                              const PreprocessorOptions& options, IncludeResolver& resolver,
                              SourceManager& sources, DiagnosticEngine& diags);

// Blanks out a leading UTF-8 byte order mark and ; // and /* */ comments with spaces (newlines kept, so positions stay valid);
// text inside "..." is left alone. Reports an unterminated block comment at its start.
// Exposed for tests.
std::string stripComments(std::string_view text, uint32_t fileId, DiagnosticEngine& diags);

}  // namespace vs11
