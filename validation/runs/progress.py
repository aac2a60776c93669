"""Progress of long runs on stderr, the one reporter of `dragval run`, `nightly` and `tables`.

On a terminal it is a tqdm bar. Anywhere else (a CI log, `2> file`) it is a plain line at a
steady cadence: percent, satellite-days done of the total, the rate and, after warm-up, an ETA:

    demo: 40% 40.0/100.0 sat-days after 0:31, 96.2 sat-days/min, ETA 0:37

The first seconds of a run are slow (the JVM compiles the propagator as it goes), so an ETA
from the rate since the start promised 44 min for a 20 s run: the ETA waits for the warm-up and
then uses only the rate since it. Work that was not done now (a resumed satellite, a cached
scenario) counts as done but not towards the rate.

    progress = Progress("demo")
    run_scenario(..., progress=progress)   # called as progress(done, total)
    progress.close()
"""

from __future__ import annotations

import math
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor, wait
from contextlib import contextmanager

from ..config.errors import InputError

# Plain lines: the first one after EVERY_S, so a run shorter than that prints none; then one
# at each further 10 % but never two within EVERY_S, and at least one every 10 × EVERY_S
# however slow the run (CI runners stop a job after about 10 min without output).
EVERY_S = 30.0
STEP_FRACTION = 0.10
SILENCE_FACTOR = 10
EVERY_ENV = "DRAGVAL_PROGRESS_EVERY_S"  # replaces EVERY_S (tests, or a terser CI log)

# The ETA appears once 5 % of the work or 20 s are behind, whichever comes first.
WARMUP_S = 20.0
WARMUP_FRACTION = 0.05


def interruptible_result(future, poll_s: float = 0.5):
    """`future.result()`, woken every `poll_s` so that Ctrl-C acts at once. The JVM owns SIGINT:
    its handler sets Python's interrupt flag from a Java thread, which does not wake a wait
    without a timeout, so ^C used to wait for the running satellites to finish."""
    while not future.done():
        wait([future], timeout=poll_s)
    return future.result()


@contextmanager
def worker_pool(workers: int, prefix: str = "dragval"):
    """A ThreadPoolExecutor whose end follows the run-folder contract: on Ctrl-C it does not
    wait for running propagations (they cannot be interrupted; the CLI exits at once, and
    finished pieces are on disk); on any other error it cancels what has not started and waits
    for the rest, so no writer outlives the folder's lock."""
    pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix=prefix)
    try:
        yield pool
    except KeyboardInterrupt:
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    except BaseException:
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    pool.shutdown()


def every_s_from_env() -> float:
    text = os.environ.get(EVERY_ENV)
    if text is None:
        return EVERY_S
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value > 0):
        raise InputError(EVERY_ENV, f"{text!r:.40} is not a number of seconds > 0",
                         f"unset it for the default of {EVERY_S:g} s")
    return value


def clock_text(seconds: float) -> str:
    """h:mm:ss, or m:ss under an hour."""
    s = int(round(max(seconds, 0.0)))
    h, rest = divmod(s, 3600)
    return f"{h}:{rest // 60:02d}:{rest % 60:02d}" if h else f"{rest // 60}:{rest % 60:02d}"


class Pace:
    """Rate and ETA of one phase of work, from (time, done) observations.

    A phase ends when the total changes or the work done goes back (`tables` replays one
    scenario after another through one callback); the next starts afresh."""

    def __init__(self, total: float = 0.0):
        self.total = float(total)
        self.t = 0.0
        self.done = 0.0
        self.phase = 0
        self._start: tuple[float, float] | None = None  # (t, done) of the first observation
        self._mark: tuple[float, float] | None = None   # (t, done) at the end of the warm-up

    def observe(self, t: float, done: float, total: float | None = None) -> None:
        total = self.total if total is None else float(total)
        if self._start is not None and (total != self.total
                                        or done < self.done - 1e-9 * max(total, 1.0)):
            self._start, self._mark = None, None
            self.phase += 1
        if self._start is None:
            self._start = (t, done)
        self.t, self.done, self.total = t, float(done), total
        if self._mark is None and (t - self._start[0] >= WARMUP_S
                                   or done - self._start[1] >= WARMUP_FRACTION * total):
            self._mark = (t, done)

    def skip_to(self, t: float, done: float) -> None:
        """Move to `done` without counting the difference as work done now."""
        if self._start is not None:
            delta = done - self.done
            self._start = (self._start[0], self._start[1] + delta)
            if self._mark is not None:
                self._mark = (self._mark[0], self._mark[1] + delta)
            self.done = float(done)
        self.observe(t, done)

    @property
    def elapsed_s(self) -> float:
        return self.t - self._start[0] if self._start else 0.0

    @property
    def fraction(self) -> float:
        return min(self.done / self.total, 1.0) if self.total > 0 else 0.0

    @property
    def warmed_up(self) -> bool:
        return self._mark is not None

    def _rate(self, since) -> float | None:
        if since is None:
            return None
        dt, dd = self.t - since[0], self.done - since[1]
        return dd / dt if dt > 0 and dd > 0 else None

    def rate_per_s(self) -> float | None:
        """Work per second since the warm-up (since the start during it); None before any."""
        return self._rate(self._mark) if self._mark else self._rate(self._start)

    def eta_s(self) -> float | None:
        """Seconds left at the rate since the warm-up; None during it or with no rate yet."""
        if self.done >= self.total:
            return 0.0 if self.total > 0 else None
        rate = self._rate(self._mark)
        return (self.total - self.done) / rate if rate else None

    def stats(self, unit: str = "sat-days") -> str:
        """', 12.3 sat-days/min, ETA 4:10' (the parts known so far)."""
        rate, eta = self.rate_per_s(), self.eta_s()
        return ((f", {rate * 60:.3g} {unit}/min" if rate else "")
                + (f", ETA {clock_text(eta)}" if eta is not None and self.done < self.total else ""))


class Progress:
    """`progress(done, total)` in satellite-days (or `unit`: a closed-loop ensemble counts
    member loops), shown as a bar on a terminal and as plain lines elsewhere. `members(finished,
    members)` puts an ensemble's finished members into the label. `clock`, `every_s` and `bar`
    are for tests (default: time.monotonic, DRAGVAL_PROGRESS_EVERY_S or 30 s, whether `stream`
    is a terminal)."""

    def __init__(self, label: str, *, total: float = 0.0, stream=None, clock=time.monotonic,
                 every_s: float | None = None, bar: bool | None = None, unit: str = "sat-days"):
        self.stream = stream if stream is not None else sys.stderr
        self.label = label
        self.base_label = label
        self.unit = unit
        self.clock = clock
        self.every_s = every_s_from_env() if every_s is None else every_s
        self.pace = Pace(total)
        self._t0: float | None = None  # the first update
        self._last: tuple[float, float, int] | None = None  # (t, fraction, phase) of the last line
        if bar is None:
            isatty = getattr(self.stream, "isatty", None)
            bar = bool(isatty and isatty())
        self._bar = None
        if bar:
            from tqdm import tqdm

            self._bar = tqdm(total=total or 1.0, unit=unit, desc=label, file=self.stream,
                             dynamic_ncols=True,
                             bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.1f}/{total:.1f} "
                                        f"{unit} [{{elapsed}}{{postfix}}]")

    def __call__(self, done: float, total: float) -> None:
        self.pace.observe(self.clock(), done, total)
        self._show()

    def skip_to(self, done: float) -> None:
        """Done without being computed now (resumed, cached): not counted in the rate."""
        self.pace.skip_to(self.clock(), done)
        self._show()

    def members(self, finished: int, members: int) -> None:
        """An ensemble's count: 'name: 12/100 members' from the next line on."""
        self.set_label(f"{self.base_label}: {finished}/{members} members")

    def set_label(self, label: str) -> None:
        self.label = label
        if self._bar is not None:
            self._bar.set_description_str(label, refresh=False)

    def line(self) -> str:
        p = self.pace
        elapsed = p.t - self._t0 if self._t0 is not None else 0.0
        finished = p.total > 0 and p.done >= p.total
        return (f"{self.label}: {100 * p.fraction:3.0f}% {p.done:.1f}/{p.total:.1f} {self.unit} "
                f"{'done in' if finished else 'after'} {clock_text(elapsed)}{p.stats(self.unit)}")

    def _show(self) -> None:
        p = self.pace
        if self._t0 is None:
            self._t0 = p.t
        if self._bar is not None:
            stats = p.stats(self.unit) + (", ETA ?" if p.eta_s() is None else "")
            self._bar.total = p.total or 1.0
            self._bar.n = p.done
            self._bar.set_postfix_str(stats[2:], refresh=False)
            self._bar.refresh()
        elif self._due():
            self._print()

    def _due(self) -> bool:
        p = self.pace
        if self._last is None:
            return p.t - self._t0 >= self.every_s  # a run shorter than that stays silent
        t, fraction, phase = self._last
        since = p.t - t
        if phase != p.phase:
            fraction = 0.0  # a new phase (tables: the next scenario) counts from its start
        return since >= self.every_s and (p.fraction - fraction >= STEP_FRACTION - 1e-12
                                          or since >= SILENCE_FACTOR * self.every_s)

    def _print(self) -> None:
        p = self.pace
        print(self.line(), file=self.stream, flush=True)
        self._last = (p.t, p.fraction, p.phase)

    def close(self) -> None:
        """End the bar; after plain lines, one more for the finished work. An interrupted or
        failed run (work left) adds nothing: its one error line is the last word."""
        if self._bar is not None:
            self._bar.close()
            return
        p = self.pace
        finished = p.total > 0 and p.done >= p.total
        if self._last is not None and finished and self._last[1:] != (p.fraction, p.phase):
            self._print()
