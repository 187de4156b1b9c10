#include "asu_eval/npy_writer.h"

#include <cstdio>
#include <memory>

namespace asu::semantic {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "npy_writer writes host-order data and declares it little endian");

namespace {

constexpr std::size_t kHeaderAlignBytes = 64;
constexpr std::size_t kPreambleBytes = 10;  // magic (6) + version (2) + header length (2)
// numpy.save leaves room for the first dimension to grow to this many digits in place.
constexpr std::size_t kGrowthAxisMaxDigits = 21;

std::size_t NumElements(const std::vector<std::size_t>& shape) {
  std::size_t n = 1;
  for (std::size_t d : shape) n *= d;
  return n;
}

template <typename T>
Status WriteTyped(const std::string& path, NpyDtype dtype, const std::vector<std::size_t>& shape,
                  const std::vector<T>& data) {
  if (data.size() != NumElements(shape)) {
    return Status::Error(path + ": npy data holds " + std::to_string(data.size()) +
                         " elements, the shape " + std::to_string(NumElements(shape)));
  }
  return WriteNpy(path, dtype, shape, data.data());
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

const char* NpyDescr(NpyDtype dtype) {
  switch (dtype) {
    case NpyDtype::kInt8:
      return "|i1";
    case NpyDtype::kUint8:
      return "|u1";
    case NpyDtype::kUint16:
      return "<u2";
    case NpyDtype::kInt32:
      return "<i4";
    case NpyDtype::kFloat32:
      return "<f4";
  }
  return "";
}

std::size_t NpyElementBytes(NpyDtype dtype) {
  switch (dtype) {
    case NpyDtype::kInt8:
    case NpyDtype::kUint8:
      return 1;
    case NpyDtype::kUint16:
      return 2;
    case NpyDtype::kInt32:
    case NpyDtype::kFloat32:
      return 4;
  }
  return 0;
}

std::string NpyHeader(NpyDtype dtype, const std::vector<std::size_t>& shape) {
  // The dictionary exactly as numpy.save (1.24) writes it, so files are byte-identical to its
  // output: "(3,)" for one dimension, "()" for none, spare spaces for the first dimension.
  std::string shape_text = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i > 0) shape_text += ", ";
    shape_text += std::to_string(shape[i]);
  }
  if (shape.size() == 1) shape_text += ",";
  shape_text += ")";
  std::string dict = std::string("{'descr': '") + NpyDescr(dtype) +
                     "', 'fortran_order': False, 'shape': " + shape_text + ", }";
  if (!shape.empty()) {
    const std::size_t digits = std::to_string(shape[0]).size();
    if (digits < kGrowthAxisMaxDigits) dict.append(kGrowthAxisMaxDigits - digits, ' ');
  }
  const std::size_t unpadded = kPreambleBytes + dict.size() + 1;  // + newline
  const std::size_t total =
      (unpadded + kHeaderAlignBytes - 1) / kHeaderAlignBytes * kHeaderAlignBytes;
  dict.append(total - unpadded, ' ');
  dict += '\n';
  const std::size_t header_len = dict.size();  // < 65536 for any shape of a few dimensions
  std::string header("\x93NUMPY\x01\x00", 8);
  header += static_cast<char>(header_len & 0xff);
  header += static_cast<char>((header_len >> 8) & 0xff);
  return header + dict;
}

Status WriteNpy(const std::string& path, NpyDtype dtype, const std::vector<std::size_t>& shape,
                const void* data) {
  const std::string header = NpyHeader(dtype, shape);
  const std::size_t data_bytes = NumElements(shape) * NpyElementBytes(dtype);
  if (data_bytes > 0 && data == nullptr) return Status::Error(path + ": npy data missing");
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) return Status::Error(path + ": cannot open for writing");
  bool ok = std::fwrite(header.data(), 1, header.size(), file.get()) == header.size();
  if (ok && data_bytes > 0) ok = std::fwrite(data, 1, data_bytes, file.get()) == data_bytes;
  ok = (std::fclose(file.release()) == 0) && ok;
  if (!ok) return Status::Error(path + ": write failed (disk full?)");
  return Status::Ok();
}

Status WriteNpy(const std::string& path, const std::vector<std::size_t>& shape,
                const std::vector<std::int8_t>& data) {
  return WriteTyped(path, NpyDtype::kInt8, shape, data);
}
Status WriteNpy(const std::string& path, const std::vector<std::size_t>& shape,
                const std::vector<std::uint8_t>& data) {
  return WriteTyped(path, NpyDtype::kUint8, shape, data);
}
Status WriteNpy(const std::string& path, const std::vector<std::size_t>& shape,
                const std::vector<std::uint16_t>& data) {
  return WriteTyped(path, NpyDtype::kUint16, shape, data);
}
Status WriteNpy(const std::string& path, const std::vector<std::size_t>& shape,
                const std::vector<std::int32_t>& data) {
  return WriteTyped(path, NpyDtype::kInt32, shape, data);
}
Status WriteNpy(const std::string& path, const std::vector<std::size_t>& shape,
                const std::vector<float>& data) {
  return WriteTyped(path, NpyDtype::kFloat32, shape, data);
}

}  // namespace asu::semantic
