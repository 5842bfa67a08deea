// URI checks for glTF buffers and images (see gltf_uri.hpp), and tinygltf
// file-system callbacks that open nothing but the files that passed them.
#include "engine/model/gltf/gltf_uri.hpp"

#include <cctype>
#include <fstream>
#include <memory>
#include <optional>
#include <system_error>

#include "engine/model/gltf/gltf_context.hpp"

namespace skinview::model::gltf {
namespace {

namespace fs = std::filesystem;

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// tinygltf 2.7.0's own decoding of file URIs (dlib::urldecode): '+' becomes a
// space, "%XY" its byte. Only used to predict the path tinygltf asks the
// callbacks for, for URIs percentDecode accepted.
std::string tinygltfDecode(std::string_view uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      out += ' ';
    } else if (uri[i] == '%' && uri.size() > i + 2) {
      out += static_cast<char>(hexValue(uri[i + 1]) * 16 + hexValue(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// tinygltf's JoinPath.
std::string joinPath(const std::string& a, const std::string& b) {
  if (a.empty()) return b;
  return a.back() == '/' ? a + b : a + "/" + b;
}

// The scheme of an absolute URI ("http" in "http://..."), RFC 3986 3.1: a
// letter, then letters, digits, '+', '-', '.', then ':' before any '/', '?'
// or '#'. Empty for a relative reference.
std::string schemeOf(std::string_view uri) {
  const size_t colon = uri.find(':');
  if (colon == std::string_view::npos || colon == 0) return {};
  if (uri.substr(0, colon).find_first_of("/?#") != std::string_view::npos) return {};
  if (!std::isalpha(static_cast<unsigned char>(uri[0]))) return {};
  for (char c : uri.substr(0, colon)) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') return {};
  }
  std::string scheme(uri.substr(0, colon));
  for (char& c : scheme) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return scheme;
}

// `path` is `folder` or inside it (both absolute and normal).
bool within(const fs::path& folder, const fs::path& path) {
  const fs::path rel = path.lexically_relative(folder);
  return !rel.empty() && *rel.begin() != "..";
}

std::string inQuotes(std::string_view s) { return "\"" + std::string(s) + "\""; }

// Checks a buffer's base64 data URI the way tinygltf 2.7.0 decodes it (it
// stops silently at the first character outside the alphabet, then refuses a
// result whose size is not byteLength with the whole URI in its message), so
// that the user learns which element is wrong and why. Empty when fine.
std::string dataUriProblem(std::string_view uri, const std::optional<uint64_t>& byteLength) {
  const size_t comma = uri.find(',');
  if (comma == std::string_view::npos) return "the data URI has no ',' before its data";
  const std::string_view header = uri.substr(0, comma);
  if (header.size() < 7 || header.substr(header.size() - 7) != ";base64") return {};  // IsDataURI's business
  const std::string_view data = uri.substr(comma + 1);
  const auto isBase64 = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
  };
  size_t symbols = 0;
  while (symbols < data.size() && isBase64(data[symbols])) ++symbols;
  size_t padding = 0;
  while (symbols + padding < data.size() && data[symbols + padding] == '=' && padding < 2) ++padding;
  if (symbols + padding != data.size()) {
    const char bad = data[symbols + padding];
    const bool printable = bad >= 0x20 && bad < 0x7f;
    return "the data URI is not valid base64 (" +
           (printable ? "'" + std::string(1, bad) + "'" : std::string("a control or non-ASCII byte")) +
           " at character " + std::to_string(comma + 1 + symbols + padding) + ")";
  }
  const uint64_t decoded = uint64_t{symbols} / 4 * 3 + (symbols % 4 == 0 ? 0 : symbols % 4 - 1);
  if (byteLength && decoded != *byteLength) {
    return "the data URI holds " + std::to_string(decoded) + " bytes but byteLength is " + std::to_string(*byteLength);
  }
  return {};
}

fs::path normalFolder(const fs::path& baseDir) {
  std::error_code ec;
  fs::path folder = fs::absolute(baseDir.empty() ? fs::path(".") : baseDir, ec).lexically_normal();
  if (ec) folder = baseDir.lexically_normal();
  // "a/b/" normalises to "a/b/" (an empty last element): drop it.
  if (folder.has_relative_path() && folder.filename().empty()) folder = folder.parent_path();
  return folder;
}

}  // namespace

Result<std::string> percentDecode(std::string_view uri) {
  std::string out;
  out.reserve(uri.size());
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') {
      out += uri[i];
      continue;
    }
    const int hi = i + 2 < uri.size() ? hexValue(uri[i + 1]) : -1;
    const int lo = i + 2 < uri.size() ? hexValue(uri[i + 2]) : -1;
    if (hi < 0 || lo < 0) return makeError("is not a valid URI (a '%' at character " + std::to_string(i) + " is not followed by two hex digits)");
    const char c = static_cast<char>(hi * 16 + lo);
    if (c == '\0') return makeError("is not a valid URI (it holds an escaped NUL, %00)");
    out += c;
    i += 2;
  }
  return out;
}

Result<std::unique_ptr<ExternalFiles>> ExternalFiles::check(const JsonScan& scan, const fs::path& baseDir,
                                                            const GltfLoadOptions& options,
                                                            std::vector<std::string>& notes) {
  const GltfLimits& limits = options.limits;
  std::unique_ptr<ExternalFiles> files(new ExternalFiles());
  files->maxFileBytes_ = limits.maxExternalFileBytes;
  const fs::path folder = normalFolder(baseDir);
  std::error_code ec;
  fs::path realFolder = fs::weakly_canonical(folder, ec);
  if (ec) realFolder = folder;
  files->tinygltfBaseDir_ = folder.string();
  uint64_t totalBytes = 0;

  struct Reference {
    std::string element;  // "buffers[0].uri"
    const std::string* uri;
    bool image;
    std::optional<uint64_t> byteLength;  // a buffer's
  };
  std::vector<Reference> references;
  for (size_t b = 0; b < scan.buffers.size(); ++b) {
    if (scan.buffers[b].uri) {
      references.push_back({element("buffers", b) + ".uri", &*scan.buffers[b].uri, false, scan.buffers[b].byteLength});
    }
  }
  for (size_t i = 0; i < scan.images.size(); ++i) {
    if (scan.images[i].uri) references.push_back({element("images", i) + ".uri", &*scan.images[i].uri, true, {}});
  }

  try {
    for (const Reference& ref : references) {
      const std::string& uri = *ref.uri;
      if (uri.empty()) continue;  // tinygltf: a .glb's BIN chunk, else its own error
      const std::string scheme = schemeOf(uri);
      // Shown in messages: a long data URI by its start only.
      const bool shorten = scheme == "data" && uri.size() > 60;
      const std::string shown = ref.element + " " + inQuotes(shorten ? uri.substr(0, 40) + "..." : uri);
      const auto addBytes = [&](uint64_t bytes) {
        totalBytes += bytes;
        if (totalBytes > limits.maxResourceBytes) {
          fail(ref.element + ": the model's external files and data URIs come to more than " +
               bytesText(limits.maxResourceBytes) + ", the limit");
        }
      };
      if (scheme == "data") {
        // Capped by its length before tinygltf decodes it (its base64 decoder
        // keeps several copies): the text is at most 4/3 of the data.
        if (uri.size() > limits.maxDataUriBytes) {
          fail(ref.element + ": a data URI of " + std::to_string(uri.size()) + " bytes is over the limit of " +
               bytesText(limits.maxDataUriBytes));
        }
        addBytes(uri.size());
        if (!tinygltf::IsDataURI(uri)) {
          const std::string why = shown + ": only base64 data URIs of type application/octet-stream, "
                                          "application/gltf-buffer, image/png, image/jpeg, image/bmp or image/gif are read";
          if (!ref.image) fail(why);
          notes.push_back(why);
        } else if (!ref.image) {
          if (const std::string problem = dataUriProblem(uri, ref.byteLength); !problem.empty()) {
            fail(ref.element + ": " + problem);
          }
        }
        continue;
      }
      if (!scheme.empty()) {
        fail(shown + ": a URI with the scheme \"" + scheme +
             "\" is not read; only data: URIs and paths relative to the model are");
      }
      Result<std::string> decoded = percentDecode(uri);
      if (!decoded) fail(shown + " " + decoded.error());
      const fs::path relative(*decoded);
      const fs::path target = relative.is_absolute() ? relative.lexically_normal() : (folder / relative).lexically_normal();
      if (!options.allowExternalFiles) {
        if (relative.is_absolute()) refuse(shown + " is outside the model's folder (an absolute path)");
        if (!within(folder, target)) refuse(shown + " is outside the model's folder");
      }
      const fs::file_status status = fs::status(target, ec);
      std::optional<std::string> missing;
      if (!fs::exists(status)) {
        missing = target.string() + " does not exist";
      } else if (!fs::is_regular_file(status)) {
        missing = target.string() + " is not a regular file";
      }
      if (missing) {
        if (!ref.image) fail(shown + ": " + *missing);
        notes.push_back(shown + ": " + *missing);
        continue;
      }
      const fs::path real = fs::canonical(target, ec);
      if (ec) fail(shown + ": " + target.string() + " cannot be resolved (" + ec.message() + ")");
      if (!options.allowExternalFiles && !within(realFolder, real)) {
        refuse(shown + " is outside the model's folder (through a symbolic link, it leads to " + real.string() + ")");
      }
      const uint64_t bytes = fs::file_size(real, ec);
      if (ec) fail(shown + ": the size of " + real.string() + " cannot be read (" + ec.message() + ")");
      if (bytes > limits.maxExternalFileBytes) {
        fail(shown + ": " + real.string() + " is " + std::to_string(bytes) + " bytes, over the limit of " +
             bytesText(limits.maxExternalFileBytes) + " for external files");
      }
      addBytes(bytes);
      const std::string key = joinPath(files->tinygltfBaseDir_, tinygltfDecode(uri));
      auto [it, added] = files->resolved_.try_emplace(key, real.string());
      if (!added && it->second != real.string()) {
        // tinygltf reads '+' as a space: "a+b.bin" and "a%20b.bin" look alike to it.
        fail(shown + ": tinygltf cannot tell it from another URI that names a different file (" + it->second +
             "); rename one of them");
      }
      files->allowed_.insert(real.string());
    }
  } catch (const GltfError& e) {
    return makeError(e.what(), e.kind);
  }
  return files;
}

tinygltf::FsCallbacks ExternalFiles::callbacks() {
  return {&ExternalFiles::fileExists, &ExternalFiles::expandFilePath, &ExternalFiles::readWholeFile,
          &ExternalFiles::writeWholeFile, this};
}

// tinygltf calls this with base_dir joined to its decoding of the URI, and,
// when that is not found, with "./" joined to it (the current folder, which
// is never ours to search). The answer is the checked file, or "" (no file).
std::string ExternalFiles::expandFilePath(const std::string& path, void* self) {
  auto* files = static_cast<ExternalFiles*>(self);
  const auto it = files->resolved_.find(path);
  if (it != files->resolved_.end()) return it->second;
  if (!path.empty() && path.rfind("./", 0) != 0 && path != files->tinygltfBaseDir_ + "/") {
    files->refusals_.push_back(path + " was asked for but is not one of the model's checked files");
  }
  return {};
}

bool ExternalFiles::fileExists(const std::string& path, void* self) {
  const auto* files = static_cast<const ExternalFiles*>(self);
  std::error_code ec;
  return files->allowed_.count(path) != 0 && fs::is_regular_file(path, ec);
}

bool ExternalFiles::readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                                  void* self) {
  auto* files = static_cast<ExternalFiles*>(self);
  const auto refuse = [&](const std::string& why) {
    files->refusals_.push_back(why);
    if (err) *err += why;
    return false;
  };
  if (files->allowed_.count(path) == 0) return refuse(path + " is not one of the model's checked files");
  std::error_code ec;
  const uint64_t bytes = fs::file_size(path, ec);
  if (ec) return refuse(path + ": its size cannot be read (" + ec.message() + ")");
  if (bytes > files->maxFileBytes_) {
    return refuse(path + " is " + std::to_string(bytes) + " bytes, over the limit of " +
                  bytesText(files->maxFileBytes_) + " for external files");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return refuse(path + " cannot be opened");
  out->resize(static_cast<size_t>(bytes));
  in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(bytes));
  out->resize(static_cast<size_t>(in.gcount()));
  // A file that grew since it was checked is read only up to its old size;
  // one that shrank is read as it is now (tinygltf then checks byteLength).
  return true;
}

bool ExternalFiles::writeWholeFile(std::string* err, const std::string& path, const std::vector<unsigned char>&,
                                   void*) {
  if (err) *err += path + ": the glTF importer writes no files";
  return false;
}

}  // namespace skinview::model::gltf
