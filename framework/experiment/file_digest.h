#pragma once
// Content digests of files for results manifests (internal to the experiment library).

#include <string>

namespace saferpath::experiment {

// The SHA-256 of the file's bytes as 64 lowercase hex digits (OpenSSL's EVP digest). Throws
// std::runtime_error naming the file when it cannot be read.
std::string file_sha256(const std::string& path);

}  // namespace saferpath::experiment
