"""The timing method every benchmark here uses.

A setting's time is a statistic over *processes*, not over frames: the frames of one run share its
caches, its thread placement and whatever else the machine was doing, so they are not independent
samples, and one run's median says little about the next run's. So:

- Each repeat of a setting is a fresh process. Within it, the first `warmup` frames are left out
  (the chapters' --warmup) and the repeat's value is the median of the remaining frames' GPU
  timestamps for one pass. A pass paid once at load (the environment light's precomputation) gives
  one value per process, so it is repeated the same way.
- The settings are interleaved: A B C, A B C, ... `repeats` times (at least 7 for a published
  figure), so that a drift of the machine's speed during the run falls on every setting alike.
- A setting is published as the median of its repeats with a distribution-free 95% confidence
  interval for that median: the order statistics X(k) and X(n+1-k) with the largest k for which
  P(X(k) <= median <= X(n+1-k)) >= 0.95 under the binomial(n, 1/2) law of how many repeats fall
  below the true median. With 7 repeats that is the smallest and the largest (98.4%), with 9 the
  second smallest and second largest (96.1%).
- Two settings are called different only when their intervals do not overlap; otherwise the
  benchmark says the machine could not separate them.

  python3 bench/timing.py --self-test     the interval's coverage and the helpers, checked
"""
import math
import os
import statistics


def interval_ranks(n, confidence=0.95):
    """The 1-based ranks (k, n + 1 - k) of the order statistics that bound the median with at least
    `confidence`; None when n is too small for any pair to reach it (n < 6 for 95%)."""
    best = None
    for k in range(1, n // 2 + 1):
        # P(k <= B <= n - k) for B ~ binomial(n, 1/2): the number of repeats below the true median.
        inside = sum(math.comb(n, i) for i in range(k, n - k + 1)) / 2 ** n
        if inside >= confidence:
            best = (k, n + 1 - k)
    return best


def coverage(n, k):
    """The probability that [X(k), X(n+1-k)] holds the median of a continuous distribution."""
    return sum(math.comb(n, i) for i in range(k, n - k + 1)) / 2 ** n


class Summary:
    """A setting's repeats: median, 95% interval of the median (None when too few) and count."""

    def __init__(self, values):
        self.values = [float(v) for v in values if v is not None and math.isfinite(v)]
        self.n = len(self.values)
        self.median = statistics.median(self.values) if self.values else float("nan")
        ranks = interval_ranks(self.n)
        ordered = sorted(self.values)
        if ranks is None:
            self.lo = self.hi = float("nan")
        else:
            self.lo, self.hi = ordered[ranks[0] - 1], ordered[ranks[1] - 1]

    @classmethod
    def published(cls, median, lo, hi, n):
        """A summary as a CSV publishes it: its median, interval (nan where there is none) and count."""
        s = cls([])
        s.n, s.median, s.lo, s.hi = int(n), float(median), float(lo), float(hi)
        return s

    @property
    def has_interval(self):
        return math.isfinite(self.lo)

    def separated_from(self, other):
        """True only when both have intervals and the intervals do not overlap."""
        return self.has_interval and other.has_interval and (self.hi < other.lo or other.hi < self.lo)

    def text(self, digits=3):
        if not self.values:
            return "n/a"
        if not self.has_interval:
            return f"{self.median:.{digits}f} (n={self.n}, no interval)"
        return f"{self.median:.{digits}f} [{self.lo:.{digits}f}, {self.hi:.{digits}f}] n={self.n}"


def interleave(settings, repeats, measure, on_round=None):
    """Runs measure(setting, round) for every setting, round after round (A B C, A B C, ...), and
    returns the list of each setting's values, in the order of `settings`; a value of None (a
    failed run) is kept as None so that the caller sees the failure. on_round(round) is called
    after each round."""
    values = [[] for _ in settings]
    for r in range(repeats):
        for i, s in enumerate(settings):
            values[i].append(measure(s, r))
        if on_round:
            on_round(r)
    return values


def pareto(points, key_time, key_error, same):
    """The Pareto front of `points` (dicts), counting a point as beaten only by one that is better
    in error and not worse in time, or better in time and not worse in error, where "better in
    time" needs separated intervals (key_time gives a Summary) and "better in error" a difference
    beyond `same(a, b)` (equal images are one point: the cheaper or first of them speaks for all).
    Returns the points on the front."""
    def faster(a, b):
        return key_time(a).separated_from(key_time(b)) and key_time(a).median < key_time(b).median

    def more_accurate(a, b):
        return key_error(a) < key_error(b) and not same(a, b)

    def not_slower(a, b):
        return not faster(b, a)

    def not_less_accurate(a, b):
        return not more_accurate(b, a)

    front = []
    for p in points:
        beaten = any(o is not p and ((more_accurate(o, p) and not_slower(o, p)) or
                                     (faster(o, p) and not_less_accurate(o, p)))
                     for o in points)
        # Of points with the same image and inseparable times, only the first is kept.
        duplicate = any(o is not p and same(o, p) and not faster(p, o) and points.index(o) < points.index(p)
                        for o in points)
        if not beaten and not duplicate:
            front.append(p)
    return front


def timed_run(cmd, timings, label, failures, device):
    """Runs a chapter whose command line writes --timings to TIMINGS: the timings file as a dict,
    with the run's device and driver noted in DEVICE; None, and LABEL with the end of its error
    output appended to FAILURES, when it fails."""
    import json
    import subprocess
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        failures.append(f"{label}: {done.stderr.strip()[-300:]}")
        return None
    with open(timings) as f:
        j = json.load(f)
    device.update(device=j["device"], driver=j["driver"])
    return j


def write_results(out, stem, rows, report):
    """A benchmark's OUT/STEM.csv (the rows, dicts with the same keys) and OUT/STEM.json (the report)."""
    import csv
    import json
    with open(os.path.join(out, stem + ".csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(out, stem + ".json"), "w") as f:
        json.dump(report, f, indent=1)


def build_tool(build, name):
    """A test program of a build (BUILD/tests/NAME), or of a packed one (BUILD/bin/NAME); None if neither."""
    return next((os.path.join(build, d, name) for d in ("tests", "bin")
                 if os.path.exists(os.path.join(build, d, name))), None)


def steady_lavapipe(publishes_times=True):
    """Sets, unless they are set, the two variables that make lavapipe's timings repeat
    (docs/accuracy-cost.md#time says why): Mesa's shader cache off, and llvmpipe without its
    rasterizer threads (only where times are published: the images do not depend on them).
    Drivers outside Mesa ignore both."""
    import os
    os.environ.setdefault("MESA_SHADER_CACHE_DISABLE", "true")
    if publishes_times:
        os.environ.setdefault("LP_NUM_THREADS", "0")


def command_line(argv, doc, positional, **defaults):
    """The positional arguments and the integer --name=N options of a benchmark's command line;
    exits with `doc` when the count of positional arguments is not `positional`."""
    import sys
    opts = dict(defaults)
    for a in argv:
        if a.startswith("--"):
            name, _, value = a[2:].partition("=")
            if name not in defaults or not value.lstrip("-").isdigit():
                sys.exit(doc)
            opts[name] = int(value)
    args = [a for a in argv if not a.startswith("--")]
    if len(args) != positional:
        sys.exit(doc)
    return args, opts


def _self_test():
    import random
    assert interval_ranks(5) is None
    assert interval_ranks(7) == (1, 7) and abs(coverage(7, 1) - 0.984375) < 1e-12
    assert interval_ranks(9) == (2, 8) and abs(coverage(9, 2) - 0.9609375) < 1e-12
    # The interval's stated coverage, checked by simulation on a skewed distribution.
    rng = random.Random(1)
    for n in (7, 9, 15):
        k, _ = interval_ranks(n)
        true_median = math.log(2)  # of the exponential distribution with rate 1
        hits = 0
        for _ in range(20000):
            s = Summary([rng.expovariate(1.0) for _ in range(n)])
            hits += s.lo <= true_median <= s.hi
        assert abs(hits / 20000 - coverage(n, k)) < 0.01, (n, hits / 20000, coverage(n, k))
    a, b = Summary([1, 1.1, 1.2, 1.0, 1.05, 1.1, 1.15]), Summary([2, 2.1, 1.9, 2.05, 2.2, 1.95, 2.0])
    assert a.separated_from(b) and b.separated_from(a)
    c = Summary([1.1, 1.3, 1.2, 1.25, 1.15, 1.0, 1.4])
    assert not a.separated_from(c)
    assert not Summary([1.0]).separated_from(Summary([5.0]))  # one repeat: nothing is separated
    assert interleave(["A", "B"], 2, lambda s, r: f"{s}{r}") == [["A0", "A1"], ["B0", "B1"]]
    order = []
    interleave(["A", "B", "C"], 2, lambda s, r: order.append(s))
    assert order == ["A", "B", "C", "A", "B", "C"]
    # Pareto: equal images are one point; a time difference inside the noise is no difference.
    # "within noise" takes as long as "cheap" (the intervals overlap) and is more accurate, so
    # "cheap" is off the front; "same image" is as accurate as "cheap" and slower.
    pts = [dict(n="cheap", t=a, e=0.5), dict(n="same image", t=b, e=0.5), dict(n="best", t=b, e=0.1),
           dict(n="within noise", t=c, e=0.3), dict(n="twin", t=c, e=0.3)]
    front = pareto(pts, lambda p: p["t"], lambda p: p["e"], lambda p, q: p["e"] == q["e"])
    assert [p["n"] for p in front] == ["best", "within noise"], [p["n"] for p in front]
    print("timing self-test ok")


if __name__ == "__main__":
    import sys
    if sys.argv[1:] == ["--self-test"]:
        _self_test()
    else:
        sys.exit(__doc__)
