"""Bounded YAML reading for scene files: YAML 1.2 numbers, a cap on nodes, aliases and depth.

PyYAML's safe loaders follow YAML 1.1, which reads ``1e-1`` (no dot) as a *string*; yaml-cpp,
and so MoveIt, writes floats that way. :class:`SceneLoader` adds YAML 1.2's float form
(``[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)?``) as an implicit resolver.

A document is first *composed* (libyaml's parser when PyYAML has it) into its node graph, in
which an alias is a shared node; before anything is constructed, the graph's *expanded* size
(every alias counted as a full copy of what it names), its alias count and its depth are
checked against :data:`MAX_YAML_NODES`, :data:`MAX_YAML_ALIASES` and :data:`MAX_YAML_DEPTH`.
A "billion laughs" document of a few hundred bytes is refused there, in microseconds, before
it can expand.
"""

from __future__ import annotations

import re
from typing import Any

import yaml

from tango_planner.errors import InputError

__all__ = ["MAX_YAML_ALIASES", "MAX_YAML_DEPTH", "MAX_YAML_NODES", "SceneLoader", "load_yaml"]

#: Most nodes of a scene document, counted with every alias expanded (a 10 000-object scene
#: has about 300 000).
MAX_YAML_NODES = 2_000_000
#: Most aliases (``*name``) in a scene document (MoveIt never writes any).
MAX_YAML_ALIASES = 1_000
#: Deepest nesting of collections in a scene document (a MoveIt scene nests about 8 deep).
MAX_YAML_DEPTH = 64

_BASE: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_FLOAT_12 = re.compile(r"^[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)$")


class SceneLoader(_BASE):
    """PyYAML's safe loader (libyaml's when available) that also reads YAML 1.2 floats."""


# ints stay ints (their resolver comes first for these characters); only what YAML 1.1 would
# leave a string, an exponent without a dot, becomes a float here
SceneLoader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_12,
                                  list("-+.0123456789"))


def _check_graph(root: yaml.Node, what: str) -> None:
    """Expanded node count, alias count and depth of a composed graph (iterative, memoised)."""
    size: dict[int, int] = {}
    depth: dict[int, int] = {}
    seen_refs = 0
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    on_path: set[int] = set()
    while stack:
        node, done = stack.pop()
        key = id(node)
        if done:
            kids = _children(node)
            size[key] = 1 + sum(size[id(k)] for k in kids)
            depth[key] = 1 + max((depth[id(k)] for k in kids), default=0)
            on_path.discard(key)
            if size[key] > MAX_YAML_NODES:
                raise InputError(f"{what}: more than {MAX_YAML_NODES} YAML nodes once its "
                                 "aliases are expanded (a YAML bomb?)")
            if depth[key] > MAX_YAML_DEPTH:
                raise InputError(f"{what}: YAML nests deeper than {MAX_YAML_DEPTH} levels")
            continue
        if key in size:  # a node reached a second time: an alias
            seen_refs += 1
            if seen_refs > MAX_YAML_ALIASES:
                raise InputError(f"{what}: more than {MAX_YAML_ALIASES} YAML aliases")
            continue
        if key in on_path:
            raise InputError(f"{what}: a YAML alias refers to its own ancestor (recursive)")
        on_path.add(key)
        stack.append((node, True))
        if len(on_path) > MAX_YAML_DEPTH:
            raise InputError(f"{what}: YAML nests deeper than {MAX_YAML_DEPTH} levels")
        stack.extend((k, False) for k in _children(node))


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    return []


def load_yaml(text: str, what: str) -> Any:
    """Parse one YAML document with the caps of the module notes.

    Parameters
    ----------
    text : str
        The document.
    what : str
        Names the source in messages (e.g. ``"scene file x.yaml"``).

    Returns
    -------
    object
        The constructed document (``None`` for an empty one).

    Raises
    ------
    InputError
        A syntax error (with its line), more than one document, a cap exceeded, or a value
        that cannot be converted (an integer of more than 4 300 digits).
    """
    loader = SceneLoader(text)
    try:
        root = loader.get_single_node()
        if root is None:
            return None
        _check_graph(root, what)
        return loader.construct_document(root)
    except InputError:
        raise
    except (ValueError, OverflowError) as exc:  # e.g. an integer of 5 000 digits
        raise InputError(f"{what}: a YAML value cannot be read ({str(exc)[:100]})") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise InputError(f"{what}: YAML syntax error{where}: {problem}") from None
    finally:
        loader.dispose()
