"""Readers shared by the postprocessing scripts: the machine's CPU model, and the stage table at
the end of a rheo run's log.txt (`name  seconds  share%` rows)."""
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
