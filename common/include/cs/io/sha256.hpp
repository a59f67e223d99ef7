// SHA-256 of bytes, as 64 lower-case hex digits (OpenSSL's EVP): the deck
// hash of every record's provenance and the checksum of each checkpoint
// dataset.
#pragma once

#include <string>
#include <string_view>

namespace cs::io {

std::string sha256_hex(std::string_view bytes);

/// True for 64 lower-case hex digits: what sha256_hex gives, nothing else
/// (a record's deck_sha256 names directories; "x/y" must not).
bool is_sha256_hex(std::string_view text);

}  // namespace cs::io
