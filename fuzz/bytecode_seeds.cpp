// fuzz_bytecode_seeds DIR SHADER...: assembles each vs_1_1 text shader into
// seeds for the bytecode target (fuzz/bytecode_fuzz.cpp): its token stream
// behind a 0x00 form byte (binary), with and without its annotations, and the
// same stream as a C DWORD array behind a 0x01 form byte. Made at run time by
// scripts/fuzz, so the seeds follow the writer as it evolves. Shaders that do
// not compile (fragments, deliberate bad inputs) are left out.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "vs11/bytecode.hpp"

namespace {

bool write(const std::filesystem::path& path, char form, const std::string& body) {
  std::ofstream out(path, std::ios::binary);
  out.put(form);
  out.write(body.data(), static_cast<std::streamsize>(body.size()));
  return static_cast<bool>(out);
}

std::string bytesOf(const std::vector<uint32_t>& tokens) {
  return std::string(reinterpret_cast<const char*>(tokens.data()), tokens.size() * sizeof(uint32_t));
}

std::string arrayOf(const std::vector<uint32_t>& tokens) {
  std::string s = "const DWORD g_vs[] = {\n";
  char word[16];
  for (uint32_t t : tokens) {
    std::snprintf(word, sizeof word, " 0x%08x,", t);
    s += word;
  }
  return s + "\n};\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: fuzz_bytecode_seeds DIR SHADER...\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  int written = 0;
  for (int i = 2; i < argc; ++i) {
    const std::filesystem::path file = argv[i];
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    vs11::CompileOptions options;
    options.fileName = file.string();
    options.includePaths = {file.parent_path().string()};
    const vs11::CompileResult compiled = vs11::compile(text.str(), options);
    if (!compiled.ok()) continue;
    const std::string stem = file.parent_path().filename().string() + "_" + file.stem().string();
    vs11::EncodeOptions annotated;
    annotated.annotations = vs11::annotationLines(text.str());
    const std::vector<uint32_t> bare = vs11::encodeBytecode(compiled.program);
    if (!write(dir / (stem + ".bin"), '\x00', bytesOf(bare)) ||
        !write(dir / (stem + "_annotated.bin"), '\x00', bytesOf(vs11::encodeBytecode(compiled.program, annotated))) ||
        !write(dir / (stem + ".h"), '\x01', arrayOf(bare))) {
      std::fprintf(stderr, "fuzz_bytecode_seeds: cannot write into %s\n", dir.string().c_str());
      return 1;
    }
    written += 3;
  }
  std::printf("fuzz_bytecode_seeds: %d seeds\n", written);
  return written > 0 ? 0 : 1;
}
