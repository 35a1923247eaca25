"""Atomic reports: a signal at the worst moment leaves no temporary file behind."""

from __future__ import annotations

import os
import signal
import tempfile

import pytest

from ergofatigue.iotools import atomic


@pytest.mark.parametrize("sig", [signal.SIGINT, *atomic.ENDING_SIGNALS])
def test_a_signal_as_the_temporary_file_is_made_leaves_nothing(tmp_path, monkeypatch, sig):
    """The signal arrives the moment mkstemp has created the file, before open_atomic knows
    its name: it waits until the cleanup knows the file, then ends the run as it would have
    (KeyboardInterrupt for Ctrl-C, Terminated for the others). Under the parallel test runner
    the process has other threads, which a signal mask alone would not hold the signal from."""
    made = tempfile.mkstemp

    def mkstemp_then_signal(*args, **kwargs):
        created = made(*args, **kwargs)
        os.kill(os.getpid(), sig)  # delivered at once unless held
        return created

    monkeypatch.setattr(tempfile, "mkstemp", mkstemp_then_signal)
    target = tmp_path / "report.json"
    target.write_text("old\n")
    handler = signal.getsignal(sig)
    ending = KeyboardInterrupt if sig == signal.SIGINT else atomic.Terminated
    with pytest.raises(ending) as ended:
        with atomic.open_atomic(target) as stream:
            stream.write("new\n")
    assert sig == signal.SIGINT or ended.value.signum == sig
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.json"]
    assert target.read_text() == "old\n"
    assert signal.getsignal(sig) == handler  # the run's handlers are gone again
