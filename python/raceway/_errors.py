"""The exceptions of raceway. The native module makes them through the factories below."""

from __future__ import annotations

import json


class Error(Exception):
    """Any raceway error that is not a scene error or a failed run (the CLI's message)."""


class SceneError(Error, ValueError):
    """A mistake in a scene, located: ``file``, ``line`` (or None), ``key`` (dotted path,
    empty for file-level errors), ``from_override`` (set with ``scene.set``/``set=``) and
    ``message`` (what is wrong); ``str(e)`` is the CLI's one-line message."""

    def __init__(self, text, file="", line=None, key="", from_override=False, message=""):
        super().__init__(text)
        self.file, self.line, self.key = file, line, key
        self.from_override, self.message = from_override, message


class RunFailed(Error):
    """The integration stopped. ``time`` is the simulated time reached, ``state_entry`` the
    state entry the solver names (or None), ``dir`` the run folder and ``result`` the
    ``RunResult`` of everything recorded up to the failure."""

    def __init__(self, message, time, dir, state_entry=None, summary=None):
        super().__init__(message)
        self.message, self.time, self.dir, self.state_entry = message, time, dir, state_entry
        self.summary = json.loads(summary) if summary else None
        self.result = None


class RunInterrupted(KeyboardInterrupt):
    """A run stopped by Ctrl-C: it finished its step, wrote its checkpoint and summary
    (status ``interrupted``) and can be resumed with ``raceway resume DIR``. ``result`` holds
    what was recorded. A subclass of KeyboardInterrupt, so Ctrl-C still ends a script."""

    def __init__(self, message, time, dir, summary=None, cause=None):
        super().__init__(message)
        self.time, self.dir, self.cause = time, dir, cause
        self.summary = json.loads(summary) if summary else None
        self.result = None


def _error(message):
    return Error(message)


def _scene_error(text, file, line, key, from_override, message):
    return SceneError(text, file, line, key, from_override, message)


def _run_failed(message, time, dir, state_entry, summary):
    return RunFailed(message, time, dir, state_entry, summary)


def _interrupted(message, time, dir, summary, cause):
    return RunInterrupted(message, time, dir, summary, cause)
