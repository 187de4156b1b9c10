#include "asu_fusion/binary_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace asu::fusion {
namespace {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

std::uint64_t Fnv1a(std::uint64_t hash, const void* data, std::size_t n) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  for (std::size_t i = 0; i < n; ++i) hash = (hash ^ p[i]) * kFnvPrime;
  return hash;
}

}  // namespace

BinaryFileWriter::BinaryFileWriter(const std::string& path)
    : path_(path), tmp_path_(path + ".tmp"), hash_(kFnvOffset) {
  out_.open(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    open_status_ =
        Status::Error("cannot open '" + tmp_path_ + "' for writing: " + std::strerror(errno));
  }
}

BinaryFileWriter::~BinaryFileWriter() {
  if (!committed_ && open_status_.ok()) {
    out_.close();
    std::remove(tmp_path_.c_str());
  }
}

void BinaryFileWriter::bytes(const void* data, std::size_t n) {
  out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
  hash_ = Fnv1a(hash_, data, n);
}

Status BinaryFileWriter::commit() {
  if (!open_status_.ok()) return open_status_;
  out_.flush();
  const bool good = static_cast<bool>(out_);
  out_.close();
  if (!good || out_.fail()) return Status::Error("error writing '" + tmp_path_ + "' (disk full?)");
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    return Status::Error("cannot rename '" + tmp_path_ + "' to '" + path_ +
                         "': " + std::strerror(errno));
  }
  committed_ = true;
  return Status::Ok();
}

BinaryFileReader::BinaryFileReader(const std::string& path) : hash_(kFnvOffset) {
  in_.open(path, std::ios::binary);
  if (!in_) {
    open_status_ = Status::Error("cannot open '" + path + "' for reading: " + std::strerror(errno));
    return;
  }
  in_.seekg(0, std::ios::end);
  const std::streamoff size = in_.tellg();
  in_.seekg(0, std::ios::beg);
  if (size < 0 || !in_) {
    open_status_ = Status::Error("cannot read '" + path + "' (not a regular file?)");
    return;
  }
  size_ = static_cast<std::uint64_t>(size);
}

bool BinaryFileReader::bytes(void* out, std::size_t n) {
  if (n > size_ - offset_) return false;
  if (!in_.read(static_cast<char*>(out), static_cast<std::streamsize>(n))) return false;
  hash_ = Fnv1a(hash_, out, n);
  offset_ += n;
  return true;
}

}  // namespace asu::fusion
