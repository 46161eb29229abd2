"""Finding and running the lightrig command-line program (no bpy here)."""

import functools
import os
import re
import shutil
import subprocess
import threading
import time
import tomllib

# A stage line of `lightrig -v`: "lightrig:   2.531 s  descent".
STAGE = re.compile(r"lightrig: +[0-9.]+ s  (.+)$")

# The errors line of `lightrig extract --measure`.
ERRORS = re.compile(r"errors +unshadowed ([0-9.]+)%  occlusion ([0-9.]+)%  preview render ([0-9.]+)%")

PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUNDLED = os.path.join(PACKAGE, "bin", "lightrig")
MANIFEST = os.path.join(PACKAGE, "blender_manifest.toml")

# What `lightrig --version` prints: "lightrig 0.1.0".
VERSION = re.compile(r"lightrig (\S+)\s*")

# A binary's version by (path, size, time of change): a panel asks at every redraw.
_versions = {}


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


@functools.cache
def addon_version():
    """This add-on's version, as its manifest gives it (read once: a panel asks at every redraw)."""
    with open(MANIFEST, "rb") as f:
        return tomllib.load(f)["version"]


def version(path):
    """The version the binary at `path` gives of itself ("0.1.0"), or None if it does not answer
    `--version` as lightrig does."""
    try:
        stat = os.stat(path)
    except OSError:
        return None
    key = (path, stat.st_size, stat.st_mtime_ns)
    if key not in _versions:
        try:
            said = subprocess.run([path, "--version"], capture_output=True, text=True, timeout=10).stdout
        except (OSError, subprocess.SubprocessError):
            said = ""
        found = VERSION.fullmatch(said)
        _versions[key] = found.group(1) if found else None
    return _versions[key]


def mismatch(path):
    """Why the binary at `path` may not run as the add-on asks, or "" if it is of the add-on's
    version: the add-on passes the options of its own version, which another may lack or read
    otherwise."""
    theirs, ours = version(path), addon_version()
    if theirs == ours:
        return ""
    if theirs is None:
        return "%s does not say its version as lightrig %s does" % (path, ours)
    return "%s is lightrig %s, this add-on %s: use the binary of the add-on's version" % (path, theirs, ours)


def problem(preferred=""):
    """Why the binary the add-on would run (`find`) may fail it, or "": there is none, or it is
    of another version."""
    try:
        return mismatch(find(preferred))
    except BinaryError as e:
        return str(e)


class Run:
    """A program running in the background, so that Blender can show what it does: the binary
    (its stage from the lines `lightrig -v` prints as each starts) or a bake, and at the end its
    outcome. `what` names it in a failure's message; a `lightrig` run that refuses its command
    line names its version too if it is not the add-on's (`mismatch`)."""

    def __init__(self, command, what="lightrig", lightrig=True):
        self.what = what
        self._binary = command[0] if lightrig else None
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
            why = said[-1] if said else "exit code %d" % self._process.returncode
            other = mismatch(self._binary) if self._binary and self._process.returncode == 2 else ""
            raise BinaryError("%s failed: %s%s" % (self.what, why, " (%s)" % other if other else ""))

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
