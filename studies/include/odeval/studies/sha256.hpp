#pragma once
// SHA-256 (FIPS 180-4), for keys that must not collide: the reference cache
// names and checks its entries by it. Implemented here because the project
// takes no new packages; tested against the FIPS example messages.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace odeval {

class Sha256 {
 public:
  Sha256();
  void update(std::string_view bytes);
  // The 32-byte digest; the object is spent afterwards (call it once).
  [[nodiscard]] std::array<std::uint8_t, 32> finish();

 private:
  void compress(const std::uint8_t* block);
  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;  // bytes hashed so far
};

// The digest of `bytes` as 64 lowercase hex digits.
[[nodiscard]] std::string sha256_hex(std::string_view bytes);

}  // namespace odeval
