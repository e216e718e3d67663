// SPDX-License-Identifier: Apache-2.0
#pragma once
// Typed errors that carry their context. Libraries throw; only apps print and exit.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace scree {

// Base of every error Scree throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input in a file the user wrote: names the file, the line and the key.
class InputError : public Error {
 public:
  InputError(const std::string& file, int line, const std::string& key, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

// A data file (scene, frame, checkpoint) that is unreadable, truncated or of another version.
class FormatError : public Error {
 public:
  FormatError(const std::string& file, const std::string& what);
};

// An input/output failure (disk full, read-only folder): names the path.
class IoError : public Error {
 public:
  IoError(const std::string& path, const std::string& what);
};

}  // namespace scree
