#include "vs11/spirv_backend.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/build_info.h>

#include <mutex>

namespace vs11 {

namespace {

std::mutex& glslangMutex() {
  static std::mutex m;
  return m;
}

EShLanguage language(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::Vertex: return EShLangVertex;
    case ShaderStage::Fragment: return EShLangFragment;
    case ShaderStage::Compute: return EShLangCompute;
  }
  return EShLangVertex;
}

std::string joinLogs(const char* info, const char* debug) {
  std::string s = info != nullptr ? info : "";
  if (debug != nullptr && *debug != '\0') {
    if (!s.empty() && s.back() != '\n') s += '\n';
    s += debug;
  }
  return s;
}

}  // namespace

SpirvResult compileGlslToSpirv(const std::string& source, ShaderStage stage, const std::string& name) {
  static std::once_flag initOnce;
  std::call_once(initOnce, [] { glslang::InitializeProcess(); });  // never finalized

  SpirvResult r;
  std::lock_guard<std::mutex> lock(glslangMutex());
  const EShLanguage lang = language(stage);
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);

  glslang::TShader shader(lang);
  const char* text = source.c_str();
  const int length = static_cast<int>(source.size());
  const char* fileName = name.c_str();
  shader.setStringsWithLengthsAndNames(&text, &length, &fileName, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
  if (!shader.parse(GetDefaultResources(), 450, false, messages)) {
    r.error = joinLogs(shader.getInfoLog(), shader.getInfoDebugLog());
    if (r.error.empty()) r.error = "glslang: parse failed";
    return r;
  }

  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    r.error = joinLogs(program.getInfoLog(), program.getInfoDebugLog());
    if (r.error.empty()) r.error = "glslang: link failed";
    return r;
  }

  const glslang::TIntermediate* intermediate = program.getIntermediate(lang);
  if (intermediate == nullptr) {
    r.error = "glslang: no intermediate code for the stage";
    return r;
  }
  glslang::SpvOptions options;
  options.validate = true;  // SPIRV-Tools validation, reported through the logger
  spv::SpvBuildLogger logger;
  std::vector<unsigned int> spirv;
  glslang::GlslangToSpv(*intermediate, spirv, &logger, &options);
  std::string log = logger.getAllMessages();
  if (log.find("error: ") != std::string::npos) {
    r.error = "glslang: " + log;
    return r;
  }
  if (spirv.empty()) {
    r.error = "glslang: empty SPIR-V module";
    return r;
  }
  r.words.assign(spirv.begin(), spirv.end());
  return r;
}

const std::string& spirvBackendVersion() {
  static const std::string version =
      "glslang " + std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
      std::to_string(GLSLANG_VERSION_PATCH) + GLSLANG_VERSION_FLAVOR + ", generator " +
      std::to_string(glslang::GetSpirvGeneratorVersion()) + ", GLSL 450 for Vulkan 1.1, SPIR-V 1.3, validated";
  return version;
}

SpirvResult emitSpirv(const Program& program, const GlslOptions& options) {
  SpirvResult r;
  GlslResult g = emitGlsl(program, options);
  if (!g.error.empty() || g.source.empty()) {
    r.error = "GLSL emission failed: " + (g.error.empty() ? std::string("no source") : g.error);
    return r;
  }
  r = compileGlslToSpirv(g.source, ShaderStage::Vertex);
  if (!r.error.empty()) {
    r.words.clear();
    r.error = "SPIR-V compilation failed: " + r.error;
  }
  return r;
}

}  // namespace vs11
