"""Timing helpers: medians of run records, runs in turns."""

import statistics


def Medians(samples):
    """Per-key medians of a list of run records (dicts); keys whose values are not floats (the
    method used, ...) are taken from the first record. None for no records."""
    if not samples:
        return None
    keys = [k for k in samples[0] if isinstance(samples[0][k], float)]
    m = {k: statistics.median(s[k] for s in samples) for k in keys}
    for k in samples[0]:
        if k not in m:
            m[k] = samples[0][k]
    return m


def TimeRuns(run, thing, runs, warmup):
    """(medians, samples) of runs calls of run(thing), after one untimed call when warmup."""
    if warmup:
        run(thing)
    samples = [run(thing) for _ in range(runs)]
    return Medians(samples), samples


def TimeInterleaved(items, run):
    """items: [(key, thing, runs, warmup)]; run(thing) times one run and returns a record with at
    least 'wall'. Warm-ups first, then the timed runs in turns (one run of each in every round),
    so that a load change on the machine hits all of them alike. Returns {key: (medians, samples)}
    (None, [] for an item of 0 runs)."""
    for _, thing, _, warmup in items:
        if warmup:
            run(thing)
    samples = {key: [] for key, _, _, _ in items}
    for round_ in range(max([runs for _, _, runs, _ in items] + [0])):
        for key, thing, runs, _ in items:
            if round_ < runs:
                samples[key].append(run(thing))
    return {key: (Medians(samples[key]), samples[key]) for key in samples}
