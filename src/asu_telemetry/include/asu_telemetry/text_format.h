// printf-style formatting into a std::string, for the monitor and the report.
#pragma once

#include <string>

namespace asu::telemetry {

std::string StrFormat(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace asu::telemetry
