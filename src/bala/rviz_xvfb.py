"""rviz on a virtual X display (xvfb-run), for the rviz configuration test and screenshots.

RvizUnderXvfb starts `xvfb-run -a -s "-screen 0 WxHx24 -fbdir DIR" rviz -d CONFIG` in its own
process group with its output in a log file, waits until rviz subscribes to the topics its
displays need (proof that it parsed the configuration and created them), reads the screen
(Xvfb's XWD frame buffer file) and stops rviz again. Needs a ROS master (ROS_MASTER_URI).
"""
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time

import rosgraph

from bala.viz.xwd import read_xwd

# Output lines of a healthy rviz on Debian that mention an error: rviz asks rospack for the
# ROS-only package media_export (for OGRE media paths) and carries on without it.
HARMLESS = (re.compile(r"\[rospack\] Error: no such package media_export"),
            re.compile(r"\[librospack\]: error while executing command"))
PROBLEM = re.compile(r"error|fail|exception|segmentation|abort|could not|unable", re.IGNORECASE)


class RvizUnderXvfb:
    def __init__(self, config, width=1600, height=1000, log_path=None):
        for tool in ("xvfb-run", "rviz"):
            if shutil.which(tool) is None:
                raise RuntimeError("%s is not installed (config/debian-packages.txt lists it; run bash tools/setup)"
                                   % tool)
        self.config, self.size = config, (width, height)
        self.fbdir = tempfile.mkdtemp(prefix="bala_xvfb_")
        self.log_path = log_path or os.path.join(self.fbdir, "rviz.log")
        self.process = None
        self._log = None  # rviz's output, kept once stop() removed the temporary folder

    def start(self):
        log = open(self.log_path, "w")
        server = "-screen 0 %dx%dx24 -fbdir %s -nolisten tcp" % (self.size[0], self.size[1], self.fbdir)
        self.process = subprocess.Popen(["xvfb-run", "-a", "-s", server, "rviz", "-d", self.config],
                                        stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        log.close()
        return self

    def alive(self):
        return self.process is not None and self.process.poll() is None

    def node_subscriptions(self):
        """{rviz node name: set of topics it subscribes}, from the master."""
        _publishers, subscribers, _services = rosgraph.Master("/bala_rviz_check").getSystemState()
        nodes = {}
        for topic, names in subscribers:
            for name in names:
                if name == "/rviz" or name.startswith("/rviz_"):
                    nodes.setdefault(name, set()).add(topic)
        return nodes

    def wait_for_topics(self, topics, timeout=60.0):
        """True once one rviz node subscribes to every topic in topics (False if rviz exits or time runs out)."""
        end = time.monotonic() + timeout
        while time.monotonic() < end and self.alive():
            if any(set(topics) <= subscribed for subscribed in self.node_subscriptions().values()):
                return True
            time.sleep(0.25)
        return False

    def screenshot(self):
        """The virtual screen as an HxWx3 BGR array."""
        with open(os.path.join(self.fbdir, "Xvfb_screen0"), "rb") as f:
            return read_xwd(f.read())

    def log_problems(self):
        """Lines of rviz's output that report a problem (the known harmless ones left out)."""
        lines = [line.rstrip() for line in self.log_text().splitlines()]
        return [line for line in lines if PROBLEM.search(line) and not any(h.search(line) for h in HARMLESS)]

    def log_text(self):
        if self._log is not None:
            return self._log
        with open(self.log_path, errors="replace") as f:
            return f.read()

    def _group_pids(self, command):
        """Processes of our group whose command name is command (read from /proc)."""
        pids = []
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            try:
                with open("/proc/%s/stat" % entry) as f:
                    stat = f.read()
            except OSError:
                continue
            name = stat[stat.index("(") + 1:stat.rindex(")")]
            pgid = int(stat[stat.rindex(")") + 2:].split()[2])
            if pgid == self.process.pid and name == command:
                pids.append(int(entry))
        return pids

    def stop(self):
        """Stops rviz first (so it does not see its X server vanish), then xvfb-run and Xvfb;
        removes the temporary folder (the log stays readable through log_text)."""
        if self.process is None or self._log is not None:
            return
        for pid in self._group_pids("rviz"):
            os.kill(pid, signal.SIGINT)
        end = time.monotonic() + 10.0
        while self._group_pids("rviz") and time.monotonic() < end:
            time.sleep(0.1)
        try:
            os.killpg(self.process.pid, signal.SIGTERM)
            self.process.wait(timeout=10)
        except ProcessLookupError:
            pass  # already gone
        except subprocess.TimeoutExpired:
            os.killpg(self.process.pid, signal.SIGKILL)
            self.process.wait()
        self._log = self.log_text()
        shutil.rmtree(self.fbdir, ignore_errors=True)

    def __enter__(self):
        return self.start()

    def __exit__(self, *_exc):
        self.stop()
