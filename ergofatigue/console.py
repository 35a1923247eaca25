"""The console script's entry point: :func:`ergofatigue.cli.main`, with a Ctrl-C that arrives
while the command line is still being imported (numpy, pydantic, the task schema, the module of
the command named: a few hundred milliseconds) ending as one during the run does: one line, exit
code 130, no traceback.

Ctrl-C is held back (blocked) during the imports rather than caught: an interrupt inside a C
extension's import can surface as some other error (numpy turns it into an ImportError).

The cyclic garbage collector is off during the imports, and what they built (modules, classes,
pydantic schemas, kept until the process ends, and what little garbage they left) is then frozen
out of its sight: otherwise it walks those objects again and again while they are being made,
about 6 % of the start-up of `evaluate` on one task (docs/performance.md).
"""

from __future__ import annotations

import gc
import signal
import sys

_HOLD = hasattr(signal, "pthread_sigmask")  # POSIX; elsewhere KeyboardInterrupt is caught
if _HOLD:
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
gc.disable()
try:
    from ergofatigue.cli import main
    from ergofatigue.cli.entry import app_for

    app_for(sys.argv[1:])  # imports the named command's module now, Ctrl-C still held back
except KeyboardInterrupt:
    print("ergofatigue: interrupted", file=sys.stderr)
    raise SystemExit(130) from None
finally:
    if _HOLD:
        if signal.SIGINT in signal.sigpending():  # pressed during the imports: end here
            print("ergofatigue: interrupted", file=sys.stderr)
            raise SystemExit(130)
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    gc.freeze()
    gc.enable()

__all__ = ["main"]
