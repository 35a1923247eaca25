"""The fast path of YAML loading: plain task files built straight from libyaml's events.

Measured need: ``python bench/bench_batch.py 2000 2`` spent 1.82 ms of CPU per task with this
path and 2.25 ms without it (2 cores, 2026-12-18): about 1 100 against 890 tasks/s on two free
cores, on either side of the batch target of 1 000 tasks/s. Per generated task, parsing takes
~0.2 ms here against ~0.6 ms in the careful loader (:mod:`ergofatigue.taskfile.yaml_loading`).

It builds mappings, lists and untagged scalars only: no anchors, aliases, tags, merge keys or
duplicate keys, at most :data:`MAX_DEPTH` deep and :data:`MAX_VALUES` values, and resolves
scalars exactly as the careful loader's :class:`Resolver`. On anything else it raises
:class:`NotPlain` and the careful loader reads the text (and words what is wrong); a plain
document of more values raises :class:`TooManyValues`, the careful loader's refusal.
``tests/taskfile/test_yaml_fast.py`` checks that both build the same data and lines.
"""

from __future__ import annotations

import re
from typing import Any

import yaml

from ergofatigue.taskfile.reading import KeyLines
from ergofatigue.taskfile.yaml_loading import MAX_DEPTH, MAX_VALUES, Resolver

try:  # libyaml's events, through PyYAML's public safe loader (its constructor is not used)
    from yaml import CSafeLoader as _Parser
except ImportError:  # pragma: no cover - PyYAML built without libyaml
    _Parser = None  # type: ignore[assignment, misc]

#: Whether the fast path exists (it needs libyaml).
AVAILABLE = _Parser is not None


class NotPlain(Exception):
    """The text uses something :func:`quick_load` leaves to the careful loader (or is not
    valid)."""


class TooManyValues(Exception):
    """A plain document of more than :data:`MAX_VALUES` values (keys not counted, as the
    careful loader counts them): refused as it would refuse it, without reading it again."""


_YAML = "tag:yaml.org,2002:"
#: Implicit resolvers by first character, the wildcard ones appended (as Resolver.resolve does).
_IMPLICIT = {
    first: tuple(rules + Resolver.yaml_implicit_resolvers.get(None, []))
    for first, rules in Resolver.yaml_implicit_resolvers.items()
    if first is not None
}
_PLAIN_INT = re.compile(r"[-+]?(?:0|[1-9][0-9]*)")
_BOOLS = yaml.constructor.SafeConstructor.bool_values


def _resolved(value: str, rules) -> Any:
    """A plain scalar's value, as the loaders would construct it, given the implicit resolvers
    of its first character."""
    tag = None
    for candidate, rule in rules:
        if rule.match(value):
            tag = candidate
            break
    if tag is None:
        return value
    if tag == _YAML + "float" and "_" not in value and ":" not in value:
        return float(value)  # what construct_yaml_float computes; .inf/.nan raise -> loaders
    if tag == _YAML + "int" and _PLAIN_INT.fullmatch(value):
        return int(value)  # beyond Python's digit limit it raises -> the loaders word it
    if tag == _YAML + "bool":
        return _BOOLS[value.lower()]
    if tag == _YAML + "null":
        return None
    raise NotPlain  # other spellings (0x1F, 1_000, sexagesimal), timestamps, merge keys


def quick_load(text: str, with_lines: bool = True) -> tuple[Any, KeyLines | None]:
    """Build a plain document straight from libyaml's events: mappings, lists and untagged
    scalars, no anchors, aliases, tags, merge keys or duplicate keys, at most
    :data:`MAX_DEPTH` deep and :data:`MAX_VALUES` values. It builds the same data and lines as
    :mod:`~ergofatigue.taskfile.yaml_loading` about 3× faster (no nodes, no constructor
    machinery); on anything else it raises :class:`NotPlain`. A document that is plain
    throughout but holds more values raises :class:`TooManyValues`.
    ``with_lines=False`` skips the lines (``None``): they are only needed to report problems.
    """
    try:
        parser = _Parser(text)
    except UnicodeError:  # lone surrogates: the loaders say what is wrong
        raise NotPlain from None
    try:
        get = parser.get_event
        if type(get()) is not yaml.StreamStartEvent:
            raise NotPlain
        start = get()
        if type(start) is not yaml.DocumentStartEvent or start.version or start.tags:
            raise NotPlain
        root, key_lines, values = _document(get, with_lines)
        if type(get()) is not yaml.DocumentEndEvent or type(get()) is not yaml.StreamEndEvent:
            raise NotPlain  # more than one document
        if values > MAX_VALUES:
            # The careful loader would build it (it is plain) and then refuse it by its count.
            raise TooManyValues
        return root, key_lines if with_lines else None
    except (yaml.YAMLError, ValueError, TypeError, KeyError, OverflowError) as error:
        raise NotPlain from error
    finally:
        parser.dispose()


_NO_KEY = object()


def _document(get, with_lines: bool) -> tuple[Any, KeyLines, int]:
    """The root value of one document, the lines of its keys and items and the number of its
    values (keys not counted), from the events ``get`` returns after the document's start."""
    # One loop over the events with the state in locals: the measured fast path (module
    # docstring). Its one call per event (_value) measured no slower than the inlined loop.
    mapping_end, sequence_end = yaml.MappingEndEvent, yaml.SequenceEndEvent
    key_lines: KeyLines = {}
    # The innermost open collection (container, its lines or None, whether it is a list, the
    # pending key of a mapping or _NO_KEY); the outer ones wait on the stack.
    container: Any = None
    lines: dict[Any, int] | None = None
    is_list, key = False, _NO_KEY
    stack: list[tuple[Any, Any, bool, Any]] = []
    root: Any = _NO_KEY
    values = 0
    while True:
        event: Any = get()
        kind = type(event)
        if kind is mapping_end or kind is sequence_end:
            if key is not _NO_KEY:
                raise NotPlain  # a key without its value: not from libyaml, but be sure
            if not stack:
                return root, key_lines, values
            container, lines, is_list, key = stack.pop()
            continue
        value, opened = _value(event, kind, len(stack))
        if root is _NO_KEY:
            root = value
            if not opened:
                return root, key_lines, 1  # the document is one scalar
        elif is_list:
            if lines is not None:
                lines[len(container)] = event.start_mark.line + 1
            container.append(value)
        elif key is _NO_KEY:  # a key: a scalar, not seen before
            if opened or value in container:
                raise NotPlain
            key = value
            if lines is not None:
                lines[value] = event.start_mark.line + 1
            continue
        else:
            container[key] = value
            key = _NO_KEY
        values += 1  # the root, an item or a value (keys are not values)
        if opened:
            if container is not None:
                stack.append((container, lines, is_list, key))
            container, is_list, key = value, kind is yaml.SequenceStartEvent, _NO_KEY
            lines = {} if with_lines else None
            if lines is not None:
                key_lines[id(value)] = lines


def _value(event: Any, kind: type, depth: int) -> tuple[Any, bool]:
    """The value an event opens or holds, and whether it opens a collection."""
    if kind is yaml.ScalarEvent:
        if event.anchor is not None or event.tag is not None:
            raise NotPlain  # anchors and explicit tags: the loaders' business
        value = event.value
        if event.implicit[0]:  # plain, not quoted: maybe a number, bool or null
            rules = _IMPLICIT.get(value[:1])
            if rules is not None:
                return _resolved(value, rules), False
        return value, False
    if kind is yaml.MappingStartEvent or kind is yaml.SequenceStartEvent:
        if event.anchor is not None or (event.tag is not None and not event.implicit):
            raise NotPlain
        if depth >= MAX_DEPTH - 2:
            raise NotPlain  # the loaders refuse it, with their message and line
        return ({} if kind is yaml.MappingStartEvent else []), True
    raise NotPlain  # aliases; a document end inside a collection cannot happen
