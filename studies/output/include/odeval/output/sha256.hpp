#pragma once
// SHA-256, for keys that must not collide: the reference cache names and
// checks its entries by it, a run's id and its tables' checksums are made of
// it. Computed by OpenSSL's libcrypto.

#include <string>
#include <string_view>

namespace odeval::output {

// The 32-byte digest of `bytes`.
[[nodiscard]] std::string sha256_bytes(std::string_view bytes);

// The digest of `bytes` as 64 lowercase hex digits.
[[nodiscard]] std::string sha256_hex(std::string_view bytes);

}  // namespace odeval::output
