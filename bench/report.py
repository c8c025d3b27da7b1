#!/usr/bin/env python3
"""Summarise one Google Benchmark JSON run of MockItNow's suite.

    bench/run --json out.json
    bench/report.py out.json                  # table + targets (text)
    bench/report.py out.json --markdown       # the same as Markdown
    bench/report.py out.json --svg chart.svg  # also an SVG bar chart
    bench/report.py out.json --check          # exit 1 if a target fails

Every figure is the median over the run's repetitions: CPU time for
ordinary benchmarks, the manual time for BM_Replay*/BM_Spy (thread CPU
time per call, measured by the benchmark itself). Python 3 stdlib only.
"""
import argparse
import json
import math
import re
import statistics
import sys

PLAIN = "BM_Plain"

# (name, reference, factor): name <= factor * reference.
TARGETS = [
    ("BM_IdlePatchable", "BM_Plain", 1.05),
    ("BM_Idle", "BM_Plain", 2.0),
    ("BM_ActiveUnmocked", "BM_Plain", 4.0),
    ("BM_MockedReturn", "BM_GMock", 0.15),
    ("BM_Workload/patchable", "BM_Workload/plain", 1.1),
]

# Issue #14's goals: printed with their ratio, not part of --check (the
# targets above) while they are open. (name, reference, factor) as above.
GOALS = [
    ("BM_MockedReturnFast", "BM_HippoMocksFree", 0.5),
    ("BM_MockedReturnFast", "BM_Plain", 3.0),
    ("BM_MockedReturn", "BM_HippoMocksFree", 1.0),
    ("BM_ReplayStrict", "BM_HippoMocksFree", 1.0),
    ("BM_ReplayScaling/100000", "BM_ReplayScaling/1000", 1.2),
]

# The other mocking libraries, measured in the same run (bench/src/peer_*.cpp
# and bench_main.cpp), and the MockItNow figures compared with each of them.
PEERS = ["BM_HippoMocksFree", "BM_HippoMocksInterface", "BM_HippoMocksReplay/10000",
         "BM_Trompeloeil", "BM_GMockNiceOnCall", "BM_GMock"]
MOCKITNOW = ["BM_MockedReturnFast", "BM_MockedReturn", "BM_ReplayStrict",
             "BM_ReplayStrictFast", "BM_ReplayIgnoreArgs", "BM_Spy"]

# Second ratio column: what else a figure is compared with.
SECOND = {
    # The inlining policy's price: the same hook with and without it.
    "BM_Workload/idle_default_policy": ["BM_Workload/idle"],
    "BM_Workload/patchable_default_policy": ["BM_Workload/patchable"],
    # A mocked call under four callers against the same chain unmocked.
    "BM_MockedReturnDeep": ["BM_PlainDeep", "BM_MockedReturn"],
    # A replayed call with its return paired (the fast redirect) against the
    # default form, and against the fast form's constant answer.
    "BM_ReplayStrictFast": ["BM_ReplayStrict", "BM_MockedReturnFast"],
    # HippoMocks' expectations scan the whole list: quadratic in N.
    "BM_HippoMocksReplay/10000": ["BM_HippoMocksReplay/1000"],
}

ORDER = [
    "BM_Plain", "BM_IdlePatchable", "BM_Idle", "BM_ActiveUnmocked",
    "BM_ActiveUnmocked_1reg", "BM_Virtual", "BM_MockedReturn", "BM_ReplayStrict",
    "BM_ReplayIgnoreArgs", "BM_Spy", "BM_MockedReturnFast", "BM_ReplayStrictFast",
    "BM_PlainDeep", "BM_MockedReturnDeep", "BM_HippoMocksFree",
    "BM_HippoMocksInterface", "BM_HippoMocksReplay/1000", "BM_HippoMocksReplay/10000",
    "BM_Trompeloeil", "BM_GMockNiceOnCall", "BM_GMock",
]


def clean(name):
    """BM_ReplayStrict/iterations:20/manual_time -> BM_ReplayStrict."""
    name = re.sub(r"/iterations:\d+", "", name)
    name = re.sub(r"/manual_time", "", name)
    name = re.sub(r"/min_time:[0-9.]+", "", name)
    return name


def load(path):
    with open(path) as f:
        data = json.load(f)
    samples = {}
    medians = {}
    for b in data.get("benchmarks", []):
        if b.get("error_occurred"):
            print("error in %s: %s" % (b.get("name"), b.get("error_message")), file=sys.stderr)
            continue
        run = b.get("run_name", b["name"])
        manual = "manual_time" in run
        key = "real_time" if manual else "cpu_time"
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
        value = b[key] * scale
        name = clean(run)
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[name] = value
        else:
            samples.setdefault(name, []).append(value)
    figures = {}
    for name in set(samples) | set(medians):
        s = samples.get(name, [])
        med = statistics.median(s) if s else medians[name]
        spread = (min(s), max(s)) if len(s) > 1 else None
        figures[name] = {"ns": med, "spread": spread, "n": len(s) or None}
    return data.get("context", {}), figures


# Left out of the charts (they stay in the tables): a quadratic peer's
# figures are 4-5 decades above the rest and would flatten every bar.
CHART_SKIP = ("BM_HippoMocksReplay/",)


def charted(names):
    return [n for n in names if not n.startswith(CHART_SKIP)]


def ordered_names(figures):
    names = [n for n in ORDER if n in figures]
    names += sorted(n for n in figures if n.startswith("BM_Workload/"))
    names += sorted(n for n in figures if n not in names)
    return names


def fmt_ns(v):
    if v >= 1e6:
        return "%.2f ms" % (v / 1e6)
    if v >= 1e4:
        return "%.1f us" % (v / 1e3)
    return "%.2f ns" % v


def rows(figures):
    plain = figures.get(PLAIN, {}).get("ns")
    wplain = figures.get("BM_Workload/plain", {}).get("ns")
    out = []
    for name in ordered_names(figures):
        f = figures[name]
        # The workload is a different program: only its own plain build compares.
        ratio = f["ns"] / plain if plain and not name.startswith("BM_Workload/") else None
        other = []
        if name.startswith("BM_Workload/") and wplain:
            other.append("%.2fx Workload/plain" % (f["ns"] / wplain))
        for ref in SECOND.get(name, []):
            if ref in figures:
                other.append("%.3fx %s" % (f["ns"] / figures[ref]["ns"], ref[3:]))
        spread = ""
        if f["spread"]:
            lo, hi = f["spread"]
            spread = "%s-%s" % (fmt_ns(lo).split()[0], fmt_ns(hi))
        out.append((name, fmt_ns(f["ns"]), "%.2f" % ratio if ratio else "-",
                    "; ".join(other), spread))
    return out


def ratio_text(r):
    """Three decimals, or three significant digits below 0.01 (a quadratic
    peer's ratio would print as 0.000)."""
    return "%.3f" % r if r >= 0.01 else "%.3g" % r


def peer_table(figures):
    """Rows: each MockItNow figure; columns: its ratio to each peer (x < 1:
    MockItNow is faster). Only benchmarks present in this run."""
    peers = [p for p in PEERS if p in figures]
    ours = [m for m in MOCKITNOW if m in figures]
    head = ["MockItNow", "median"] + ["x " + p[3:] for p in peers]
    body = []
    for m in ours:
        v = figures[m]["ns"]
        body.append([m, fmt_ns(v)] + [ratio_text(v / figures[p]["ns"]) for p in peers])
    body.append(["(peer median)", ""] + [fmt_ns(figures[p]["ns"]) for p in peers])
    return head, body


def check(figures, targets=TARGETS):
    results = []
    for name, ref, factor in targets:
        if name not in figures or ref not in figures:
            results.append((name, ref, factor, None, None))
            continue
        r = figures[name]["ns"] / figures[ref]["ns"]
        results.append((name, ref, factor, r, r <= factor))
    return results


def machine(context):
    caches = ", ".join("L%d%s %dK" % (c["level"], c["type"][0].lower(), c["size"] // 1024)
                       for c in context.get("caches", []) if c.get("type") != "Instruction")
    load = context.get("load_avg")
    return "%s CPUs @ %.0f MHz%s; load average %s; %s; library %s" % (
        context.get("num_cpus", "?"), context.get("mhz_per_cpu", 0),
        (", " + caches) if caches else "",
        " ".join("%.2f" % x for x in load) if load else "?",
        context.get("date", ""), context.get("library_build_type", "?"))


def text_bars(figures, width=40):
    """A log-scale text bar chart of every figure against BM_Plain."""
    plain = figures.get(PLAIN, {}).get("ns")
    if not plain:
        return ""
    names = [n for n in charted(ordered_names(figures)) if not n.startswith("BM_Workload/")]
    top = max(figures[n]["ns"] / plain for n in names)
    span = math.log10(max(top, 10))
    lines = []
    for n in names:
        r = figures[n]["ns"] / plain
        bar = "#" * max(1, int(round(width * (math.log10(r) + 0.05) / (span + 0.05)))) if r >= 1 else "|"
        lines.append("%-24s %-*s %.2fx" % (n, width, bar, r))
    wplain = figures.get("BM_Workload/plain", {}).get("ns")
    if wplain:
        lines.append("")
        for n in sorted(x for x in figures if x.startswith("BM_Workload/")):
            r = figures[n]["ns"] / wplain
            bar = "#" * max(1, int(round(width * (math.log10(r) + 0.05) / (span + 0.05)))) if r >= 1 else "|"
            lines.append("%-24s %-*s %.2fx" % (n, width, bar, r))
    lines.append("(log scale: the full width is %.0fx)" % (10 ** span))
    return "\n".join(lines)


def svg(figures, path):
    plain = figures[PLAIN]["ns"]
    wplain = figures.get("BM_Workload/plain", {}).get("ns")
    items = []
    for n in charted(ordered_names(figures)):
        if n.startswith("BM_Workload/"):
            if wplain:
                items.append((n + " (vs Workload/plain)", figures[n]["ns"] / wplain))
        else:
            items.append((n, figures[n]["ns"] / plain))
    left, bar_w, row_h, top = 290, 460, 22, 40
    hi = max(r for _, r in items)
    decades = max(1, math.ceil(math.log10(hi)))

    def x(r):
        return left + bar_w * max(0.0, math.log10(max(r, 1.0))) / decades

    h = top + row_h * len(items) + 40
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" '
           'font-family="monospace" font-size="12">' % (left + bar_w + 90, h),
           '<rect width="100%" height="100%" fill="white"/>',
           '<text x="10" y="20" font-size="14">MockItNow benchmarks: median time as a '
           'multiple of BM_Plain (log scale)</text>']
    for d in range(decades + 1):
        xd = left + bar_w * d / decades
        out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ccc"/>'
                   % (xd, top - 5, xd, h - 30))
        out.append('<text x="%.1f" y="%d" text-anchor="middle">%gx</text>' % (xd, h - 15, 10 ** d))
    for i, (n, r) in enumerate(items):
        y = top + i * row_h
        color = "#4a7" if r <= 2.0 else ("#da4" if r <= 20 else "#c55")
        out.append('<text x="%d" y="%d" text-anchor="end">%s</text>' % (left - 8, y + 14, n))
        out.append('<rect x="%d" y="%d" width="%.1f" height="%d" fill="%s"/>'
                   % (left, y + 3, max(1.0, x(r) - left), row_h - 6, color))
        out.append('<text x="%.1f" y="%d">%.2fx</text>' % (x(r) + 5, y + 14, r))
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("json")
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--svg")
    ap.add_argument("--check", action="store_true", help="exit 1 if a target fails")
    a = ap.parse_args()
    context, figures = load(a.json)
    if PLAIN not in figures:
        sys.exit("report.py: %s has no %s" % (a.json, PLAIN))
    table = rows(figures)
    results = check(figures)
    goals = check(figures, GOALS)
    phead, pbody = peer_table(figures)
    print("Machine: " + machine(context))
    print()
    head = ("benchmark", "median", "x Plain", "other ratios", "range over repetitions")
    if a.markdown:
        print("| " + " | ".join(head) + " |")
        print("|---|---:|---:|---|---|")
        for r in table:
            print("| " + " | ".join(r) + " |")
    else:
        w = [max(len(str(r[i])) for r in table + [head]) for i in range(len(head))]
        for r in [head] + table:
            print("  ".join(str(c).ljust(w[i]) for i, c in enumerate(r)).rstrip())
    print()
    if len(phead) > 2:
        if a.markdown:
            print("MockItNow against its peers, same run (each cell: MockItNow's median / the peer's):")
            print()
            print("| " + " | ".join(phead) + " |")
            print("|---|---:|" + "---:|" * (len(phead) - 2))
            for r in pbody:
                print("| " + " | ".join(r) + " |")
        else:
            print("MockItNow against its peers, same run (MockItNow's median / the peer's):")
            w = [max(len(r[i]) for r in pbody + [phead]) for i in range(len(phead))]
            for r in [phead] + pbody:
                print("  " + "  ".join(c.rjust(w[i]) if i else c.ljust(w[i])
                                       for i, c in enumerate(r)).rstrip())
        print()
    for title, res in (("Targets", results), ("Goals of issue #14 (not checked)", goals)):
        if a.markdown:
            print("%s:" % title)
            print()
            print("| target | ratio | holds |")
            print("|---|---:|---|")
        else:
            print("%s:" % title)
        for name, ref, factor, r, ok in res:
            label = "%s <= %g x %s" % (name, factor, ref)
            verdict = "missing" if ok is None else ("yes" if ok else "NO")
            rs = "-" if r is None else "%.3f" % r
            if a.markdown:
                print("| %s | %s | %s |" % (label, rs, verdict))
            else:
                print("  %-50s %7s  %s" % (label, rs, verdict))
        print()
    if a.markdown:
        print("```")
    print(text_bars(figures))
    if a.markdown:
        print("```")
    if a.svg:
        svg(figures, a.svg)
    if a.check and any(ok is not True for *_, ok in results):
        sys.exit(1)


if __name__ == "__main__":
    main()
