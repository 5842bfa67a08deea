#pragma once
// The C-style preprocessor Microsoft's assemblers ran before assembling: comments
// (; // /* */), object-like #define with '\' continuation, #undef, #include "file" / <file>,
// #if/#ifdef/#ifndef/#elif/#else/#endif, #error, #warning, #pragma (ignored).
// Bounded: include depth, self-inclusion and macro expansion size are capped.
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
  unsigned maxIncludeDepth = 32;          // nesting of #include, the main file counting as 1
  std::size_t maxExpandedTokens = 1u << 20;  // total tokens produced by macro expansion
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
