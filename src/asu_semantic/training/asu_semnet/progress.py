"""A small progress bar on stderr (no dependency): items done, rate, ETA, and a running value."""
import sys
import time


class Progress:
    def __init__(self, total, label, width=30, stream=sys.stderr):
        self.total, self.label, self.width, self.stream = total, label, width, stream
        self.start = time.time()
        self.done = 0
        self.tty = stream.isatty()
        self.last_print = 0.0

    def update(self, n, info=""):
        self.done += n
        now = time.time()
        if not self.tty and now - self.last_print < 10.0 and self.done < self.total:
            return
        self.last_print = now
        frac = self.done / max(self.total, 1)
        filled = int(frac * self.width)
        rate = self.done / max(now - self.start, 1e-9)
        eta = (self.total - self.done) / max(rate, 1e-9)
        line = (f"{self.label} [{'#' * filled}{'.' * (self.width - filled)}] {self.done}/{self.total}"
                f" {rate:.0f}/s eta {eta:.0f}s {info}")
        self.stream.write(("\r" if self.tty else "") + line + ("" if self.tty else "\n"))
        self.stream.flush()

    def close(self):
        if self.tty:
            self.stream.write("\n")
            self.stream.flush()
