#!/usr/bin/python3
"""export_fps: 227x227 frames per second of the offline exporter (export_corpus: render, pack
with np.savez, write), all 22 scenes x 1 clip at 10 Hz, 2 worker processes, into a
temporary folder. Prints one JSON object."""
import json
import shutil
import sys
import tempfile

from bala import corpus_export


def main():
    jobs = int(sys.argv[1]) if len(sys.argv) > 1 else 2
    out = tempfile.mkdtemp(prefix="bala_export_bench_")
    try:
        index = corpus_export.export_corpus(out, None, clips_per_scene=1, first_seed=300900, rate_hz=10.0,
                                            size=227, jobs=jobs, progress=False)
    finally:
        shutil.rmtree(out, ignore_errors=True)
    e = index["export"]
    print(json.dumps({"export_fps": e["frames_per_second"], "export_frames": e["frames"],
                      "export_seconds": e["seconds"], "export_jobs": jobs}))


if __name__ == "__main__":
    main()
