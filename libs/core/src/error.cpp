// SPDX-License-Identifier: Apache-2.0
#include "scree/core/error.h"

namespace scree {
namespace {
std::string located(const std::string& file, int line, const std::string& key,
                    const std::string& what) {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line);
  if (!key.empty()) s += ": key '" + key + "'";
  return s + ": " + what;
}
}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& key,
                       const std::string& what)
    : Error(located(file, line, key, what)), file_(file), line_(line), key_(key) {}

FormatError::FormatError(const std::string& file, const std::string& what)
    : Error(file + ": " + what) {}

IoError::IoError(const std::string& path, const std::string& what) : Error(path + ": " + what) {}

}  // namespace scree
