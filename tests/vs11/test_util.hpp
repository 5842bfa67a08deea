#pragma once
// Shared helpers for the vs11 tests.
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "vs11/assemble.hpp"
#include "vs11/interpreter.hpp"

namespace vs11::test {

inline CompileResult compileText(std::string_view src, CompileOptions opts = {}) {
  if (opts.fileName == "<input>") opts.fileName = "test.vsh";
  return compile(src, opts);
}

// Compiles and asserts there are no errors (warnings allowed).
inline Program compileOk(std::string_view src, CompileOptions opts = {}) {
  CompileResult r = compileText(src, opts);
  EXPECT_TRUE(r.ok()) << r.formatted();
  return r.program;
}

inline std::size_t countSeverity(const CompileResult& r, Severity s) {
  std::size_t n = 0;
  for (const auto& d : r.diagnostics) n += d.severity == s ? 1u : 0u;
  return n;
}

// True when some diagnostic has this severity, position (0 = any) and message fragment.
inline bool hasDiag(const CompileResult& r, Severity s, uint32_t line, uint32_t col, std::string_view fragment) {
  for (const auto& d : r.diagnostics)
    if (d.severity == s && (line == 0 || d.line == line) && (col == 0 || d.column == col) &&
        d.message.find(fragment) != std::string::npos)
      return true;
  return false;
}

#define EXPECT_DIAG(result, sev, line, col, fragment)                                 \
  EXPECT_TRUE(::vs11::test::hasDiag(result, ::vs11::Severity::sev, line, col, fragment)) \
      << "wanted " #sev " at " << (line) << ":" << (col) << " containing '" << (fragment) << "'; got:\n" \
      << (result).formatted()

// Runs `body` wrapped in a vs_1_1 header (plus `dcl`s of v0..v3) for one vertex.
inline VertexOutputs runWith(const Program& p, std::vector<Vec4> inputs, std::vector<Vec4> constants = {}) {
  inputs.resize(kInputRegisters, Vec4{0.0f, 0.0f, 0.0f, 1.0f});
  InterpreterInputs in{inputs, constants};
  return runVertex(p, in);
}

inline void expectVec(const Vec4& got, const Vec4& want, float tol = 0.0f) {
  EXPECT_NEAR(got.x, want.x, tol) << "x";
  EXPECT_NEAR(got.y, want.y, tol) << "y";
  EXPECT_NEAR(got.z, want.z, tol) << "z";
  EXPECT_NEAR(got.w, want.w, tol) << "w";
}

}  // namespace vs11::test
