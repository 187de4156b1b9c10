// Writes NumPy .npy files (format version 1.0): little-endian data in C order after a header
// padded with spaces to a multiple of 64 bytes (newline included), as numpy.save writes them, so
// numpy.load (and memory mapping) reads them without copying.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/status.h"

namespace asu::semantic {

enum class NpyDtype { kInt8, kUint8, kUint16, kInt32, kFloat32 };

// NumPy's descr string ("|i1", "|u1", "<u2", "<i4", "<f4") and the size of one element in bytes.
const char* NpyDescr(NpyDtype dtype);
std::size_t NpyElementBytes(NpyDtype dtype);

// The complete header (magic, version, length, dictionary, padding, newline).
std::string NpyHeader(NpyDtype dtype, const std::vector<std::size_t>& shape);

// Writes the array (product(shape) elements of dtype at data, host order = little endian) to path,
// replacing the file. The error names the path.
Status WriteNpy(const std::string& path, NpyDtype dtype, const std::vector<std::size_t>& shape,
                const void* data);

// Typed conveniences: the element count must match the shape (an error otherwise).
Status WriteNpy(const std::string& path, const std::vector<std::size_t>& shape,
                const std::vector<std::int8_t>& data);
Status WriteNpy(const std::string& path, const std::vector<std::size_t>& shape,
                const std::vector<std::uint8_t>& data);
Status WriteNpy(const std::string& path, const std::vector<std::size_t>& shape,
                const std::vector<std::uint16_t>& data);
Status WriteNpy(const std::string& path, const std::vector<std::size_t>& shape,
                const std::vector<std::int32_t>& data);
Status WriteNpy(const std::string& path, const std::vector<std::size_t>& shape,
                const std::vector<float>& data);

}  // namespace asu::semantic
