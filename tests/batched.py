"""Many random cases per hypothesis example.

Hypothesis spends about 2 ms on each example on the 2-core reference machine (its engine and
bookkeeping; measured on a test that only draws four floats), ten to fifty times what the model's
vectorised functions take for a case: a property test of 1000 examples was 2–3 s of overhead.
Such tests draw :data:`CASES` cases per example and check them together, in one vectorised call
(:func:`cases`, :func:`rows_of`: one array per argument) or one by one (:func:`many`: a list),
with ``max_examples`` divided by :data:`CASES` (:func:`examples`): the same number of random
cases, each drawn by the same strategy (hypothesis's boundary values included), for a fraction
of the time. A failing example is shrunk all the same: the other cases shrink towards their
simplest values and the failing one stands out.
"""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

#: Cases drawn per hypothesis example.
CASES = 20


def cases(*strategies: st.SearchStrategy) -> st.SearchStrategy[tuple[np.ndarray, ...]]:
    """:data:`CASES` draws of ``strategies`` together, as one array per strategy."""
    return rows_of(st.tuples(*strategies))


def rows_of(row: st.SearchStrategy[tuple]) -> st.SearchStrategy[tuple[np.ndarray, ...]]:
    """:data:`CASES` draws of a strategy of tuples, as one array per place in the tuple."""
    rows = st.lists(row, min_size=CASES, max_size=CASES)
    return rows.map(lambda drawn: tuple(np.array(column) for column in zip(*drawn, strict=True)))


def many(case: st.SearchStrategy) -> st.SearchStrategy[list]:
    """:data:`CASES` draws of ``case``, as a list."""
    return st.lists(case, min_size=CASES, max_size=CASES)


def examples(total_cases: int) -> int:
    """``max_examples`` for ``total_cases`` random cases drawn :data:`CASES` at a time."""
    return max(1, total_cases // CASES)
