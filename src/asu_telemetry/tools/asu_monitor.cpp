// asu_monitor: live terminal dashboard of the ASU_* LCM channels (README.md). Plain ANSI, works
// over ssh; --once prints one snapshot for scripts.
#include <sys/ioctl.h>
#include <unistd.h>
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "asu_telemetry/dashboard.h"
#include "asu_telemetry/lcm_link.h"
#include "asu_telemetry/telemetry_state.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

double NowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Options {
  std::string url = "udpm://239.255.76.67:7667?ttl=0";
  std::string prefix = "ASU_";
  bool once = false;
  double wait_s = 2.0;    // --once: how long to listen
  double period_s = 0.5;  // refresh period
  int color = -1;         // -1: when stdout is a terminal
  double stale_after_s = 3.0;
  bool help = false;
};

void Usage(std::FILE* out) {
  std::fprintf(out,
               "usage: asu_monitor [--url URL] [--prefix ASU_] [--once [--wait S]] [--period S]\n"
               "                   [--color | --no-color] [--stale-after S]\n"
               "Live dashboard of the ASU_* LCM channels; Ctrl-C quits. --once listens "
               "--wait seconds\n(default 2), prints one snapshot and exits 0, or 1 when nothing "
               "was received (2: bad arguments,\nLCM not started). Default URL %s\n",
               Options().url.c_str());
}

bool ParseArgs(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto text = [&](std::string* out) {
      if (i + 1 >= argc) return false;
      *out = argv[++i];
      return true;
    };
    auto number = [&](double* out) {
      if (i + 1 >= argc) return false;
      char* end = nullptr;
      *out = std::strtod(argv[++i], &end);
      return *end == '\0' && *out > 0.0;
    };
    bool ok = true;
    if (a == "--url")
      ok = text(&o->url);
    else if (a == "--prefix")
      ok = text(&o->prefix);
    else if (a == "--once")
      o->once = true;
    else if (a == "--wait")
      ok = number(&o->wait_s);
    else if (a == "--period")
      ok = number(&o->period_s);
    else if (a == "--stale-after")
      ok = number(&o->stale_after_s);
    else if (a == "--color")
      o->color = 1;
    else if (a == "--no-color")
      o->color = 0;
    else if (a == "-h" || a == "--help")
      o->help = true;
    else
      ok = false;
    if (!ok) {
      std::fprintf(stderr, "asu_monitor: bad argument '%s'\n", a.c_str());
      return false;
    }
  }
  return true;
}

class Receiver {
 public:
  explicit Receiver(asu::telemetry::TelemetryState* state) : state_(state) {}
  void onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    state_->ingest(channel, rbuf->data, static_cast<int>(rbuf->data_size), NowS());
  }

 private:
  asu::telemetry::TelemetryState* state_;
};

int TerminalWidth() {
  winsize ws{};
  if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 20) return ws.ws_col;
  return 160;
}

// Handles LCM traffic for up to seconds.
void Listen(lcm::LCM& lcm, double seconds) {
  const double end = NowS() + seconds;
  while (!g_stop) {
    const double left_ms = (end - NowS()) * 1e3;
    if (left_ms <= 0) return;
    if (lcm.handleTimeout(static_cast<int>(left_ms) + 1) < 0) return;
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!ParseArgs(argc, argv, &o)) {
    Usage(stderr);
    return 2;
  }
  if (o.help) {
    Usage(stdout);
    return 0;
  }
  lcm::LCM lcm(o.url);
  if (!lcm.good()) {
    std::fprintf(stderr, "asu_monitor: %s\n",
                 asu::telemetry::ExplainLcmStartFailure(o.url).c_str());
    return 2;
  }
  asu::telemetry::TelemetryState state;
  Receiver receiver(&state);
  lcm.subscribe(o.prefix + ".*", &Receiver::onMessage, &receiver);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const bool tty = isatty(STDOUT_FILENO);
  asu::telemetry::DashboardOptions d;
  d.url = o.url;
  d.stale_after_s = o.stale_after_s;

  if (o.once) {
    Listen(lcm, o.wait_s);
    d.color = o.color == 1;
    d.width = 0;
    std::fputs(asu::telemetry::RenderDashboard(state, NowS(), d).c_str(), stdout);
    if (state.messages == 0) {
      std::fprintf(stderr, "asu_monitor: no %s* messages on %s within %.1f s\n", o.prefix.c_str(),
                   o.url.c_str(), o.wait_s);
      return 1;
    }
    return 0;
  }
  d.color = o.color == -1 ? tty : o.color == 1;
  if (tty) std::fputs("\x1b[?25l", stdout);  // hide the cursor
  while (!g_stop) {
    Listen(lcm, o.period_s);
    d.width = tty ? TerminalWidth() : 0;
    const std::string frame = asu::telemetry::RenderDashboard(state, NowS(), d);
    // Home and clear below, then the frame: no flicker, and a plain log when piped.
    std::fputs(tty ? ("\x1b[H\x1b[J" + frame).c_str() : (frame + "\n").c_str(), stdout);
    std::fflush(stdout);
  }
  if (tty) std::fputs("\x1b[?25h", stdout);
  return 0;
}
