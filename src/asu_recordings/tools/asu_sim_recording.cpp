// asu_sim_recording --out DIR [--format tum|redwood|7scenes] [--seed N] [--frames N] [--area M2]
// [--noise none|gaussian|kinect|kinect_v1] [--pitch-deg DOWN (20)]: writes a recording of a
// generated house in one of the dataset layouts, with known poses and labelled ground truth (see
// sim_sequence.h).
#include <iostream>
#include <string>

#include "sim_sequence.h"

int main(int argc, char** argv) {
  asu::recordings::SimSequenceConfig config;
  const char* usage =
      "usage: asu_sim_recording --out DIR [--format tum|redwood|7scenes] [--seed N] [--frames N]"
      " [--area M2] [--noise MODEL] [--pitch-deg DOWN]\n";
  for (int i = 1; i < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "-h" || k == "--help") {
      std::cout << usage;
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "asu_sim_recording: " << k << " needs a value\n" << usage;
      return 2;
    }
    const std::string v = argv[i + 1];
    try {
      if (k == "--out") {
        config.directory = v;
      } else if (k == "--format") {
        if (!asu::recordings::ParseFormat(v, &config.format)) throw std::invalid_argument(v);
      } else if (k == "--seed") {
        config.seed = static_cast<std::uint32_t>(std::stoul(v));
      } else if (k == "--frames") {
        config.frames = std::stoi(v);
      } else if (k == "--area") {
        config.floor_area_m2 = std::stod(v);
      } else if (k == "--pitch-deg") {
        config.pitch_down_rad = std::stod(v) * 3.14159265358979323846 / 180.0;
      } else if (k == "--noise") {
        config.noise = v;
      } else {
        std::cerr << "asu_sim_recording: unknown option " << k << "\n" << usage;
        return 2;
      }
    } catch (const std::exception&) {
      std::cerr << "asu_sim_recording: bad value for " << k << ": " << v << "\n";
      return 2;
    }
  }
  asu::recordings::SimSequence written;
  if (asu::Status s = asu::recordings::WriteSimSequence(config, &written); !s.ok()) {
    std::cerr << "asu_sim_recording: " << s.message() << "\n";
    return 1;
  }
  std::cout << "asu_sim_recording: wrote " << written.stamp_s.size() << " frames ("
            << asu::recordings::FormatName(config.format) << ") to " << config.directory << "\n";
  return 0;
}
