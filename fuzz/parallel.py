"""One campaign on several processes or a Dask cluster: shards of ``run_campaign``, one corpus.

Shard k of a campaign with seed s is ``run_campaign`` with seed ``s * 1000 + k`` (so it is
reproduced alone by ``python -m fuzz run --seed s*1000+k``), the same families, time budget,
shrinking and greedy reduction. Each shard writes its shrunk failures to a private temporary
directory and returns them with its tally; the coordinator writes them into the corpus (under
their content-hash names, so a case found twice is one file) and adds the tallies up. So a
cluster needs no shared file system, only the same environment on its workers. Each shard keeps
up to ``per_kind`` examples a defect kind.

Imports: ``fuzz.campaign``; distributed only for ``scheduler=``.
"""
import asyncio
import concurrent.futures
import json
import os
import sys
import tempfile
import time

from .campaign import Tally, run_campaign


def shard_seed(seed, shard):
    """The seed of shard ``shard`` of a campaign seeded ``seed``."""
    return seed * 1000 + shard


def run_shard(target_name, families, seconds, seed, per_kind, shrink_seconds, timeout, memory_mb):
    """Run one shard; return its ``Tally`` and the files it saved, ``{name: text}``."""
    with tempfile.TemporaryDirectory(prefix="earclip-fuzz-") as out:
        tally = run_campaign(target_name, families, seconds, seed, out, per_kind=per_kind,
                             shrink_seconds=shrink_seconds, timeout=timeout, memory_mb=memory_mb,
                             progress=None)
        files = {}
        for name in sorted(os.listdir(out)):
            with open(os.path.join(out, name), encoding="utf-8") as handle:
                files[name] = handle.read()
    tally.saved = [os.path.basename(p) for p in tally.saved]
    return tally, files


def run_parallel(target_name, families=None, seconds=60.0, seed=0, out_dir=None, workers=None,
                 scheduler=None, per_kind=3, shrink_seconds=60.0, timeout=10.0, memory_mb=2048,
                 progress=sys.stderr):
    """Run ``workers`` shards in local processes, or on the Dask cluster at ``scheduler``.

    With a scheduler, ``workers`` defaults to the cluster's thread count. Returns the summed
    ``Tally``, whose ``saved`` lists the corpus files written.
    """
    out_dir = out_dir or os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus",
                                      target_name.replace(":", "_"))
    arguments = (target_name, families, seconds)
    options = (per_kind, shrink_seconds, timeout, memory_mb)
    started = time.monotonic()
    if scheduler:
        from distributed import Client
        with Client(scheduler) as client:
            count = workers or sum(w.get("nthreads", 1)
                                   for w in client.scheduler_info()["workers"].values()) or 1
            futures = [client.submit(run_shard, *arguments, shard_seed(seed, k), *options,
                                     pure=False) for k in range(count)]
            results = _gather(futures, count, started, seconds, progress)
    else:
        count = workers or 1
        with concurrent.futures.ProcessPoolExecutor(max_workers=count) as pool:
            futures = [pool.submit(run_shard, *arguments, shard_seed(seed, k), *options)
                       for k in range(count)]
            results = _gather(futures, count, started, seconds, progress)
    total = Tally()
    for tally, files in results:
        _add(total, tally)
        total.saved.extend(p for p in write_files(out_dir, files, target_name) if p not in total.saved)
    return total


def _gather(futures, count, started, seconds, progress, step=10.0):
    """Wait for every shard in order, with a line now and then on ``progress``."""
    results = []
    for k, future in enumerate(futures):
        while True:
            try:
                results.append(future.result(timeout=step))
                break
            except (TimeoutError, concurrent.futures.TimeoutError, asyncio.TimeoutError):
                if progress is not None:
                    left = max(0.0, seconds - (time.monotonic() - started))
                    progress.write(f"[{count} shards] {k} done, about {left:.0f} s left\n")
                    progress.flush()
    return results


def _add(total, tally):
    total.cases += tally.cases
    total.failing += tally.failing
    total.flaky += tally.flaky
    for kind, n in tally.by_kind.items():
        total.by_kind[kind] = total.by_kind.get(kind, 0) + n
    for kind, n in tally.saved_by_kind.items():
        total.saved_by_kind[kind] = total.saved_by_kind.get(kind, 0) + n
    for family, (cases, failing) in tally.by_family.items():
        counts = total.by_family.setdefault(family, [0, 0])
        counts[0] += cases
        counts[1] += failing


def write_files(out_dir, files, target_name):
    """Write a shard's corpus files into ``out_dir``; return the rings files' paths."""
    os.makedirs(out_dir, exist_ok=True)
    written = []
    for name, text in files.items():
        path = os.path.join(out_dir, name)
        if name.endswith(".meta.json"):
            meta = json.loads(text)
            rings_path = path[:-len(".meta.json")] + ".json"
            meta["reproduce"] = (f"python -m fuzz replay {os.path.relpath(rings_path)} "
                                 f"--target {target_name}")
            text = json.dumps(meta, indent=1) + "\n"
        else:
            written.append(path)
        with open(path, "w", encoding="utf-8") as handle:
            handle.write(text)
    return written
