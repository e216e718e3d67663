// SPDX-License-Identifier: Apache-2.0
#pragma once
// Thin RAII and error handling over the HDF5 C API, private to scree_io. Writers throw
// h5::WriteError (the caller names the target and turns it into IoError); readers throw
// FormatError naming the file, because a file that does not read as expected is damaged or
// not ours. Not thread-safe: Debian's HDF5 is built without its thread-safety option.
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace scree::io::h5 {

// Turns off HDF5's printing of its error stack (once per process); errors become exceptions.
void silenceErrors();
// The innermost description on HDF5's error stack, or "" when it is empty.
std::string lastError();

class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Handle() { close(); }
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now and reports whether HDF5 succeeded (a file's close flushes it: it can fail).
  bool close();

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// --- writing (throw WriteError) ---
void writeAttr(hid_t loc, const char* name, const std::string& value);
void writeAttr(hid_t loc, const char* name, std::int32_t value);
void writeAttr(hid_t loc, const char* name, std::int64_t value);
void writeAttr(hid_t loc, const char* name, std::uint64_t value);
void writeAttr(hid_t loc, const char* name, double value);
Handle createGroup(hid_t loc, const char* name);
// A contiguous, untimed dataset of `dims` written from `data` (which may be null when empty).
Handle writeDataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                    const std::vector<hsize_t>& dims, const void* data);
// A scalar fixed-length string dataset (for text too long for an attribute's 64 KiB limit).
void writeStringDataset(hid_t loc, const char* name, const std::string& value);

// --- reading (throw FormatError naming `path`) ---
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& what) const;

  bool hasAttr(hid_t loc, const char* name) const;
  std::string stringAttr(hid_t loc, const char* name) const;
  std::int64_t intAttr(hid_t loc, const char* name) const;
  std::uint64_t u64Attr(hid_t loc, const char* name) const;
  double doubleAttr(hid_t loc, const char* name) const;

  Handle openGroup(hid_t loc, const char* name) const;
  Handle openDataset(hid_t loc, const std::string& name) const;
  std::vector<hsize_t> dims(hid_t dataset, const std::string& name) const;
  // The dataset's stored type class and element size in bytes.
  std::pair<H5T_class_t, std::size_t> storedType(hid_t dataset, const std::string& name) const;
  void read(hid_t dataset, const std::string& name, hid_t mem_type, void* buffer) const;
  std::string stringDataset(hid_t loc, const char* name) const;
  std::size_t linkCount(hid_t group) const;

 private:
  Handle openAttr(hid_t loc, const char* name, H5T_class_t expected) const;
  std::string path_;
};

}  // namespace scree::io::h5
