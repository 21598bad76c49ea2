"""Torch thread count and device selection, shared by the nodes, the scripts and the benchmark.

torch.set_num_threads() sizes torch's OpenMP pool (convolutions via oneDNN/mkldnn), but not the
thread pool of the OpenBLAS that Debian's torch calls for matrix products (libopenblas0-pthread,
through the libblas.so.3 alternative): OpenBLAS keeps its own pthreads, one per core. set_threads()
sizes both, so that a node given `threads: 1` really uses one core.
"""
import ctypes
import os

import torch


def loaded_blas_library():
    """Path of the BLAS shared library mapped into this process (after torch's first matmul), or ""."""
    torch.mm(torch.ones(2, 2), torch.ones(2, 2))  # make sure BLAS is loaded
    try:
        with open("/proc/self/maps") as maps:
            paths = {line.split()[-1] for line in maps if "blas" in line and "/" in line}
    except OSError:
        return ""
    preferred = sorted(p for p in paths if "openblas" in os.path.basename(p))
    return (preferred or sorted(paths) or [""])[0]


def _openblas_set_num_threads(threads):
    path = loaded_blas_library()
    if "openblas" not in os.path.basename(path):
        return False
    try:
        library = ctypes.CDLL(path)
        library.openblas_set_num_threads(ctypes.c_int(threads))
    except (OSError, AttributeError):
        return False
    return True


_interop_set = False


def set_threads(threads):
    """Uses `threads` cores for torch's own kernels and for OpenBLAS. Returns a one-line summary."""
    global _interop_set
    threads = int(threads)
    if threads < 1:
        raise ValueError("threads must be >= 1, got %d" % threads)
    torch.set_num_threads(threads)
    if not _interop_set:
        try:  # inter-op parallelism only adds contention here; it can be set once per process
            torch.set_num_interop_threads(1)
        except RuntimeError:
            pass
        _interop_set = True
    blas = _openblas_set_num_threads(threads)
    return "torch threads %d, OpenBLAS threads %s" % (torch.get_num_threads(), threads if blas else "untouched")


def select_device(name="auto"):
    """'auto' -> CUDA when available, else CPU; 'cpu' or 'cuda[:N]' explicitly (error if absent)."""
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    device = torch.device(name)
    if device.type == "cuda" and not torch.cuda.is_available():
        raise RuntimeError("device %r requested but CUDA is not available" % name)
    if device.type not in ("cpu", "cuda"):
        raise ValueError("unsupported device %r (auto, cpu or cuda)" % name)
    return device
