"""Readers shared by the postprocessing scripts: the machine's CPU model, and the stage table and
run summary at the end of a rheo run's log.txt (`name  seconds  share%` rows, then the
`total (wall)`, steps, pair-interaction and peak-memory lines)."""
import re

_STAGE_ROW = re.compile(r"(\S[\w ]*?)\s+([0-9.]+)\s+([0-9.]+)%$")


def cpu_model(default="unknown CPU"):
    """The `model name` of /proc/cpuinfo, or `default`."""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return default


def stage_rows(lines):
    """[(stage, seconds)] of the stage-table rows among `lines` (other lines are skipped)."""
    rows = []
    for line in lines:
        m = _STAGE_ROW.match(line.strip())
        if m:
            rows.append((m.group(1), float(m.group(2))))
    return rows


_SUMMARY = {
    "total_wall_s": (re.compile(r"total \(wall\)\s+([0-9.]+)"), float),
    "steps": (re.compile(r"(\d+) steps, \d+ particle-steps"), int),
    "rate_mps": (re.compile(r"([0-9.]+) M particle-steps/s"), float),
    "neighbours": (re.compile(r"\(([0-9.]+) neighbours per particle\)"), float),
    "peak_mb": (re.compile(r"peak memory ([0-9.]+) MB"), float),
}


def summary(lines):
    """The run summary among `lines`: a dict with whichever of total_wall_s, steps, rate_mps
    (M particle-steps/s), neighbours (per particle) and peak_mb the log has (the last value of
    each, as a restarted run's log holds one summary per leg)."""
    out = {}
    for line in lines:
        for key, (pattern, kind) in _SUMMARY.items():
            m = pattern.search(line)
            if m:
                out[key] = kind(m.group(1))
    return out
