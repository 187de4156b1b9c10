// Little-endian binary streams with a running FNV-1a hash, shared by the volume and mesh files.
// The host must be little-endian (checked at compile time), so values are copied as they lie in
// memory. Files are streamed: a large volume is never held twice in memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "asu_core/status.h"

namespace asu::fusion {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "binary formats assume a little-endian host");

// Writes path + ".tmp"; commit() renames it onto path, so a failed write never replaces a good
// file. The temporary file is removed when the writer is destroyed uncommitted.
class BinaryFileWriter {
 public:
  explicit BinaryFileWriter(const std::string& path);
  ~BinaryFileWriter();
  Status openStatus() const { return open_status_; }
  void bytes(const void* data, std::size_t n);
  template <typename T>
  void value(const T& v) {
    bytes(&v, sizeof(T));
  }
  std::uint64_t hash() const { return hash_; }
  Status commit();

 private:
  std::string path_, tmp_path_;
  std::ofstream out_;
  Status open_status_ = Status::Ok();
  std::uint64_t hash_;
  bool committed_ = false;
};

// Reads a whole file; every read past its end fails (returns false).
class BinaryFileReader {
 public:
  explicit BinaryFileReader(const std::string& path);
  Status openStatus() const { return open_status_; }
  bool bytes(void* out, std::size_t n);
  template <typename T>
  bool value(T* v) {
    return bytes(v, sizeof(T));
  }
  std::uint64_t size() const { return size_; }
  std::uint64_t offset() const { return offset_; }
  std::uint64_t hash() const { return hash_; }

 private:
  std::ifstream in_;
  Status open_status_ = Status::Ok();
  std::uint64_t size_ = 0, offset_ = 0;
  std::uint64_t hash_;
};

}  // namespace asu::fusion
