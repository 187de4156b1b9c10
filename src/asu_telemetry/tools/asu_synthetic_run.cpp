// asu_synthetic_run --out FILE [--duration S] [--no-referee]: writes the deterministic synthetic
// run of synthetic_run.h as an LCM log (the test fixture is made with the defaults: 40 s).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "asu_telemetry/synthetic_run.h"

namespace {
constexpr char kUsage[] =
    "usage: asu_synthetic_run --out FILE.lcmlog [--duration S] [--no-referee]\n"
    "Writes the deterministic synthetic run (synthetic_run.h) as an LCM log; default 40 s.\n"
    "--no-referee leaves out ASU_REFEREE (a run without the simulator's referee).\n";
}  // namespace

int main(int argc, char** argv) {
  asu::telemetry::SyntheticRunConfig config;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--duration" && i + 1 < argc) {
      config.duration_s = std::atof(argv[++i]);
    } else if (a == "--no-referee") {
      config.referee = false;
    } else if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else {
      std::fprintf(stderr, "asu_synthetic_run: bad argument '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (out.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  if (asu::Status s = asu::telemetry::WriteSyntheticRun(config, out); !s.ok()) {
    std::fprintf(stderr, "asu_synthetic_run: %s\n", s.message().c_str());
    return 1;
  }
  std::printf("asu_synthetic_run: wrote %s (%.0f s)\n", out.c_str(), config.duration_s);
  return 0;
}
