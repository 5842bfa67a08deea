#pragma once
// SHA-256 (FIPS 180-4), for content-addressed cache keys: a collision-resistant
// digest, so that no crafted input can make two shaders share a cache entry.
// Not for secrets (no constant-time guarantees are needed or given).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace skinview {

using Sha256Digest = std::array<uint8_t, 32>;

// Incremental hashing: update() any number of times, then digest() once.
class Sha256 {
 public:
  Sha256();
  void update(std::span<const std::byte> bytes);
  void update(std::string_view text);
  // Finishes the hash; the object must not be updated afterwards.
  Sha256Digest digest();

 private:
  void compressBlock(const uint8_t* block);

  std::array<uint32_t, 8> state_;
  std::array<uint8_t, 64> buffer_{};
  size_t buffered_ = 0;      // bytes in buffer_
  uint64_t totalBytes_ = 0;  // message length so far
};

Sha256Digest sha256(std::string_view text);

// Lower-case hexadecimal, two digits per byte.
std::string toHex(std::span<const uint8_t> bytes);

}  // namespace skinview
