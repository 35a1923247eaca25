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


def test_an_ignored_ctrl_c_does_not_hide_a_termination(tmp_path, monkeypatch):
    """Ctrl-C ignored (a job started in the background) and SIGTERM in the same moment: the
    deferred SIGINT does nothing, the SIGTERM still ends the run."""
    made = tempfile.mkstemp

    def mkstemp_then_signals(*args, **kwargs):
        created = made(*args, **kwargs)
        os.kill(os.getpid(), signal.SIGINT)
        os.kill(os.getpid(), signal.SIGTERM)
        return created

    monkeypatch.setattr(tempfile, "mkstemp", mkstemp_then_signals)
    ignored = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        with pytest.raises(atomic.Terminated):
            with atomic.open_atomic(tmp_path / "report.json") as stream:
                stream.write("new\n")
    finally:
        signal.signal(signal.SIGINT, ignored)
    assert list(tmp_path.iterdir()) == []


def test_a_signal_while_the_handlers_are_swapped_leaves_them_restored(tmp_path, monkeypatch):
    """SIGTERM right after Ctrl-C's deferring handler is set, before its own is: the run ends
    and Ctrl-C's handler is the original again (not a deferring one for the rest of the
    process)."""
    original = signal.getsignal(signal.SIGINT)
    swap = signal.signal

    def swap_then_signal(number, handler):
        previous = swap(number, handler)
        if number == signal.SIGINT and handler is not original:
            os.kill(os.getpid(), signal.SIGTERM)
        return previous

    monkeypatch.setattr(signal, "signal", swap_then_signal)
    with pytest.raises(atomic.Terminated):
        with atomic.open_atomic(tmp_path / "report.json") as stream:
            stream.write("new\n")
    monkeypatch.undo()
    assert signal.getsignal(signal.SIGINT) == original
    assert list(tmp_path.iterdir()) == []
