"""Finding and running the lightrig command-line program (no bpy here)."""

import os
import re
import shutil
import subprocess
import threading
import time

# A stage line of `lightrig -v`: "lightrig:   2.531 s  descent".
STAGE = re.compile(r"lightrig: +[0-9.]+ s  (.+)$")

# The errors line of `lightrig extract --measure`.
ERRORS = re.compile(r"errors +unshadowed ([0-9.]+)%  occlusion ([0-9.]+)%  preview render ([0-9.]+)%")

BUNDLED = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "bin", "lightrig")


class BinaryError(Exception):
    """The binary is missing or failed; the message is for the user."""


def find(preferred=""):
    """The binary to run: the preference if set, else the one bundled in the add-on, else the
    one on PATH."""
    if preferred:
        path = os.path.abspath(os.path.expanduser(preferred))
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            raise BinaryError("lightrig binary not found at %s (see the add-on's preferences)" % path)
        return path
    for candidate in (BUNDLED, BUNDLED + ".exe"):
        if os.path.isfile(candidate):
            if not os.access(candidate, os.X_OK):
                # Blender's extension installer unpacks zips without the executable bit.
                os.chmod(candidate, os.stat(candidate).st_mode | 0o755)
            return candidate
    on_path = shutil.which("lightrig")
    if on_path:
        return on_path
    raise BinaryError("lightrig binary not found: set its path in the add-on's preferences or put it on PATH")


class Run:
    """A program running in the background, so that Blender can show what it does: the binary
    (its stage from the lines `lightrig -v` prints as each starts) or a bake, and at the end its
    outcome. `what` names it in a failure's message."""

    def __init__(self, command, what="lightrig"):
        self.what = what
        try:
            self._process = subprocess.Popen(
                command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, encoding="utf-8", errors="replace"
            )
        except OSError as e:
            raise BinaryError("could not run %s: %s" % (command[0], e)) from e
        self.started = time.monotonic()
        self._lines = []
        # A thread drains stderr, which would otherwise fill its pipe and stop the binary.
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self):
        for line in self._process.stderr:
            self._lines.append(line.rstrip("\n"))

    def stage(self):
        """What the binary is doing now ("descent"), or "" before its first stage."""
        stages = (m.group(1) for m in map(STAGE.match, reversed(self._lines)) if m)
        return next(stages, "")

    def notes(self):
        """After it ended: what it noted of its work ("note: ..."), as it said it."""
        self._reader.join()
        return [line[len("lightrig: "):] for line in self._lines if line.startswith("lightrig: note: ")]

    def errors(self):
        """After it ended: the rig's errors in % that `extract --measure` printed, as `lightrig
        compare` measures them ({"occlusion", "unshadowed", "render"}), or None if it printed none."""
        self._reader.join()
        found = next(filter(None, map(ERRORS.match, self._lines)), None)
        if found is None:
            return None
        return dict(zip(("unshadowed", "occlusion", "render"), map(float, found.groups())))

    def seconds(self):
        return time.monotonic() - self.started

    def finished(self):
        """Whether it has ended, well or not (see check)."""
        return self._process.poll() is not None

    def check(self):
        """After it ended: raises BinaryError with its message if it failed."""
        self._reader.join()
        if self._process.returncode != 0:
            message = [line for line in self._lines if line.strip()]
            # A usage error (clap's, exit 2) ends in "For more information, try '--help'."; its
            # "error:" line says what was wrong (an older binary refusing an option it lacks).
            said = [line for line in message if line.startswith(("error:", "lightrig: error:"))] or message
            raise BinaryError("%s failed: %s" % (self.what, said[-1] if said else "exit code %d" % self._process.returncode))

    def wait(self, timeout=600):
        """Blocks until it ends; raises BinaryError if it failed or took over `timeout` s."""
        try:
            self._process.wait(timeout)
        except subprocess.TimeoutExpired as e:
            self.cancel()
            raise BinaryError("%s took longer than %d s" % (self.what, timeout)) from e
        self.check()

    def cancel(self):
        """Stops it if it still runs; the binary and a bake write their files at their end, so a
        stopped run leaves none (in the run's temporary folder, removed with it)."""
        if self._process.poll() is None:
            self._process.kill()
            self._process.wait()
        self._reader.join()
