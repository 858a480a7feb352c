"""The dam-break references of tests/validation/data/dam_break_front.csv (Koshizuka & Oka 1996
geometry: a column L wide and 2L high in a tank 4L long; T = t sqrt(2 g / L), Z = x_front / L):
the two numerical solutions of the ideal problem (`ko_mps`: Koshizuka & Oka's MPS computation;
`violeau`: an SPH solution after Violeau 2012), which agree within 1-2 % up to T = 2.9 and whose
mean is the reference, and the experiment (`ko_exp`), which lags them by 10-19 % (gate removal,
bed friction, 3D effects that a 2D laminar model does not represent).

The front of a run is measured as in tests/validation/test_dam_break_front.cpp: the leading fluid
particle with another within 3 spacings behind it (isolated droplets skipped), plus half a spacing
(the edge of the volume the particle stands for)."""
import csv
import os

import numpy as np

DATA = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "validation", "data",
                    "dam_break_front.csv")


def series():
    """{source: (T array, Z array)} of the reference file."""
    out = {}
    with open(DATA) as f:
        for row in csv.reader(line for line in f if not line.startswith("#")):
            if row[0] == "source":
                continue
            out.setdefault(row[0], []).append((float(row[1]), float(row[2])))
    return {k: (np.array([p[0] for p in v]), np.array([p[1] for p in v])) for k, v in out.items()}


_SERIES = series()


def numerical(T):
    """The mean of the two numerical solutions at T."""
    mps, sph = _SERIES["ko_mps"], _SERIES["violeau"]
    return 0.5 * (np.interp(T, *mps) + np.interp(T, *sph))


def experiment(T):
    return np.interp(T, *_SERIES["ko_exp"])


def front(xs, spacing):
    """The front of a run's fluid particles' x coordinates (see the module's text)."""
    fx = np.sort(np.asarray(xs))[::-1]
    lead = fx[-1]
    for k in range(len(fx) - 1):
        if fx[k] - fx[k + 1] < 3.0 * spacing:
            lead = fx[k]
            break
    return lead + 0.5 * spacing
