"""Perception benchmark (not a test): prints one JSON object, merged by tools/bench.py into
results/bench.json.

  gemm_gflops              a 2048^3 float32 torch matmul on the same threads (the practical peak)
  cnn_forward_ms           raw CNN forward, batch 1, median (the selected CPU backend, default mkldnn),
                           on a prepared input tensor: the network alone
  cnn_forward_<backend>_ms the same for every CPU backend (what was tried)
  cnn_gflops               the CNN's convolution FLOPs / cnn_forward_ms
  cnn_node_ms              frame published -> noun vector received, through ROS and cnn_node, median,
                           frames back to back
  cnn_forward_interleaved_ms  the raw forward timed in this process, in blocks alternating with the node's
  cnn_node_overhead_ratio  cnn_node_ms / cnn_forward_interleaved_ms (same moments, same conditions)
  cnn_node_10hz_ms         the same round trip with 100 ms between frames (the camera's cadence),
  cnn_forward_10hz_ms      and the raw forward at that cadence
  lstm_step_ms             one frame through lstm_node's logic: projection, window recurrence, candidates
  offline_fps              frames per second through CNN + LSTM in batch mode over a corpus
                           (read + decode + CNN + LSTM windows), a real one if given, else synthetic

Models: --model-dir (default models/ when it holds a manifest, else an untrained set of the same
architecture in a temporary folder: timings do not depend on the weights' values).
"""
import argparse
import json
import os
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np
import torch

from bala.perception import cnn as cnn_module
from bala.perception import lstm as lstm_module
from bala.perception.corpus import Corpus
from bala.perception.model_files import ModelSet
from bala.perception.runtime import loaded_blas_library, set_threads
from bala.perception.streams import VerbStream


def _median_ms(function, repeats, warmup=5):
    for _ in range(warmup):
        function()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1e3


def gemm_gflops(size=2048, repeats=10):
    a, b = torch.randn(size, size), torch.randn(size, size)
    return 2.0 * size ** 3 / (_median_ms(lambda: torch.mm(a, b), repeats, 2) * 1e-3) / 1e9


def cnn_forward_ms(cnn, backend, repeats=60):
    """Median forward of a normalised batch-1 frame (for mkldnn including the layout conversions)."""
    encoder = cnn_module.NounEncoder(cnn, torch.device("cpu"), backend)
    frame = np.random.default_rng(0).integers(0, 256, (1, 227, 227, 3), dtype=np.uint8)
    x = encoder.prepare(frame)
    return _median_ms(lambda: encoder.forward(x), repeats)


def lstm_step_ms(models, repeats=200):
    stream = VerbStream(models, torch.device("cpu"), top_k=5)
    vectors = torch.rand(repeats + stream.window.window + 10, 4096).numpy()
    counter = iter(range(len(vectors)))
    for _ in range(stream.window.window):  # fill the window first
        i = next(counter)
        stream.push(0.1 * i, vectors[i])

    def step():
        i = next(counter)
        stream.push(0.1 * i, vectors[i])
    return _median_ms(step, repeats, warmup=5)


def offline_fps(models, corpus_root, batch=16):
    corpus = Corpus(corpus_root)
    encoder = cnn_module.NounEncoder(models.cnn)
    recurrence = lstm_module.VerbRecurrence(models.lstm)
    window = models.window
    frames_done = 0
    start = time.perf_counter()
    for clip in corpus.clips:
        frames = corpus.frames(clip)
        vectors = torch.cat([encoder.encode(frames[i:i + batch]) for i in range(0, len(frames), batch)])
        recurrence.windows(vectors, min(window, len(frames)))
        frames_done += len(frames)
    return frames_done / (time.perf_counter() - start), frames_done


def package_command(name):
    """Command that runs one of bala's Python entry points from the package's source folder
    (they are not executable themselves: catkin's devel relays are)."""
    import rospkg
    return [sys.executable, os.path.join(rospkg.RosPack().get_path("bala"), "scripts", name)]


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def cnn_node_ms(model_dir, threads, cnn, backend, runs=((60, 10, 0.0),)):
    """Starts a private roscore and cnn_node; publishes frames one at a time and times each round
    trip; in alternating blocks of 10, this process times the same CNN forward (raw, prepared
    input), so that both see the same conditions on a machine shared with other jobs and their
    ratio is the node's own overhead. runs: (frames, warmup, gap seconds between frames) each;
    returns one (node ms, raw ms) pair of medians per run."""
    import rosgraph
    env = dict(os.environ)
    env["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % _free_port()
    env.setdefault("ROS_HOME", tempfile.mkdtemp(prefix="bala-bench-ros-"))
    os.environ.update({"ROS_MASTER_URI": env["ROS_MASTER_URI"], "ROS_HOME": env["ROS_HOME"]})
    core = subprocess.Popen(["roscore", "-p", env["ROS_MASTER_URI"].rsplit(":", 1)[1]], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    node = None
    try:
        deadline = time.time() + 30
        while not rosgraph.is_master_online(env["ROS_MASTER_URI"]):
            if time.time() > deadline or core.poll() is not None:
                raise RuntimeError("roscore did not start")
            time.sleep(0.2)
        node = subprocess.Popen(package_command("cnn_node") + ["__ns:=/bala", "_model_dir:=" + model_dir,
                                 "_threads:=%d" % threads, "_device:=cpu"], env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        import rospy
        from rospy.numpy_msg import numpy_msg
        from sensor_msgs.msg import Image

        from bala.msg import FeatureVector
        rospy.init_node("bench_perception", anonymous=True, disable_signals=True)
        received = {}
        condition = threading.Condition()

        def on_vector(msg):
            now = time.perf_counter()
            with condition:
                received[msg.header.stamp.to_nsec()] = now
                condition.notify_all()
        sub = rospy.Subscriber("/bala/noun_vector", numpy_msg(FeatureVector), on_vector, queue_size=10)
        pub = rospy.Publisher("/bala/frame", Image, queue_size=1)
        deadline = time.time() + 60
        while pub.get_num_connections() == 0 or sub.get_num_connections() == 0:
            if time.time() > deadline or node.poll() is not None:
                raise RuntimeError("cnn_node did not come up: %s" % (node.stderr.read() if node.poll() is not None
                                                                      else "timeout"))
            time.sleep(0.1)
        frame = np.random.default_rng(1).integers(0, 256, (1, 227, 227, 3), dtype=np.uint8)
        rgb = frame.tobytes()
        encoder = cnn_module.NounEncoder(cnn, torch.device("cpu"), backend)
        prepared = encoder.prepare(frame)

        def settle():
            time.sleep(0.01)  # let the other process's OpenMP threads stop spinning

        def raw_block(count, gap_s=0.0):
            times = []
            for _ in range(count):
                start = time.perf_counter()
                encoder.forward(prepared)
                times.append(time.perf_counter() - start)
                if gap_s:
                    time.sleep(gap_s)
            return times

        stamps = iter(range(1000, 1 << 30))

        def node_block(count, gap_s):
            times = []
            for _ in range(count):
                msg = Image(height=227, width=227, encoding="rgb8", step=227 * 3, data=rgb)
                msg.header.stamp = rospy.Time(next(stamps))
                key = msg.header.stamp.to_nsec()
                sent = time.perf_counter()
                pub.publish(msg)
                with condition:
                    if not condition.wait_for(lambda: key in received, timeout=5.0):
                        raise RuntimeError("no noun vector within 5 s")
                times.append(received[key] - sent)
                if gap_s:
                    time.sleep(gap_s)
            return times

        medians = []
        for frames, warmup, gap_s in runs:
            node_block(warmup, gap_s)
            raw_block(warmup)
            latencies, raw = [], []
            block = 10
            for _ in range(max(1, frames // block)):  # alternate blocks: both see the same load
                settle()
                raw += raw_block(block, gap_s)
                settle()
                latencies += node_block(block, gap_s)
            medians.append((statistics.median(latencies) * 1e3, statistics.median(raw) * 1e3))
        rospy.signal_shutdown("benchmark done")
        return medians
    finally:
        for proc in (node, core):
            if proc is not None and proc.poll() is None:
                proc.terminate()
                try:
                    proc.wait(10)
                except subprocess.TimeoutExpired:
                    proc.kill()


def main(argv=None):
    parser = argparse.ArgumentParser(prog="bench_perception", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--model-dir", default="", help="model set (default models/ if present, else untrained)")
    parser.add_argument("--corpus", default="", help="corpus for offline_fps (default data/corpus/heldout if present, "
                                                     "else a synthetic one)")
    parser.add_argument("--backend", default="mkldnn", choices=cnn_module.NounEncoder.BACKENDS)
    parser.add_argument("--node-frames", type=int, default=60)
    parser.add_argument("--no-node", action="store_true", help="skip the ROS measurement")
    args = parser.parse_args(argv)
    set_threads(args.threads)
    scratch = tempfile.mkdtemp(prefix="bala-bench-")
    try:
        model_dir, model_note = args.model_dir, "given"
        if not model_dir:
            if os.path.exists(os.path.join("models", "manifest.json")):
                model_dir, model_note = os.path.abspath("models"), "shipped"
            else:
                from bala.perception.synthetic import write_untrained_model_set
                model_dir, model_note = os.path.join(scratch, "models"), "untrained (no shipped models yet)"
                write_untrained_model_set(model_dir, window=40)
        models = ModelSet(model_dir)
        corpus, corpus_note = args.corpus, "given"
        if not corpus:
            if os.path.exists(os.path.join("data", "corpus", "heldout", "index.json")):
                corpus, corpus_note = os.path.join("data", "corpus", "heldout"), "data/corpus/heldout"
            else:
                from bala.perception.synthetic import write_corpus
                corpus, corpus_note = os.path.join(scratch, "corpus"), "synthetic (8 clips x 60 frames)"
                write_corpus(corpus, seeds=[0, 1], frames=60)
        results = {"perception_threads": args.threads, "perception_models": model_note,
                   "perception_blas": os.path.basename(loaded_blas_library()),
                   "cnn_backend": args.backend, "offline_corpus": corpus_note}
        results["gemm_gflops"] = round(gemm_gflops(), 1)
        for backend in cnn_module.NounEncoder.BACKENDS:
            results["cnn_forward_%s_ms" % backend] = round(cnn_forward_ms(models.cnn, backend), 3)
        results["cnn_forward_ms"] = results["cnn_forward_%s_ms" % args.backend]
        flops = cnn_module.conv_flops(models.cnn.variant)
        results["cnn_gflops"] = round(flops / (results["cnn_forward_ms"] * 1e-3) / 1e9, 1)
        results["cnn_gflops_per_gemm_gflops"] = round(results["cnn_gflops"] / results["gemm_gflops"], 3)
        results["lstm_step_ms"] = round(lstm_step_ms(models), 3)
        results["lstm_window"] = models.window
        fps, frames = offline_fps(models, corpus)
        results["offline_fps"] = round(fps, 1)
        results["offline_frames"] = frames
        if not args.no_node:
            # Back to back, then at the camera's 10 Hz (the node idles ~90 ms between frames).
            (node, raw), (node_10hz, raw_10hz) = cnn_node_ms(model_dir, args.threads, models.cnn, args.backend,
                                                             ((args.node_frames, 10, 0.0), (20, 5, 0.1)))
            results["cnn_node_ms"] = round(node, 3)
            results["cnn_forward_interleaved_ms"] = round(raw, 3)
            results["cnn_node_overhead_ratio"] = round(node / raw, 3)
            results["cnn_node_10hz_ms"] = round(node_10hz, 3)
            results["cnn_forward_10hz_ms"] = round(raw_10hz, 3)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    width = max(len(k) for k in results)
    for key in sorted(results):
        print("%-*s  %s" % (width, key, results[key]), file=sys.stderr)
    print(json.dumps(results, sort_keys=True))
    return 0
