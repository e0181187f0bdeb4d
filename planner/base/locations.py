"""Where a field is in a YAML/JSON text: the line and column an error message points at."""

from __future__ import annotations


def locate(text: str, loc: tuple, *, skip: frozenset[str] = frozenset()) -> tuple[int, int] | None:
    """(line, column), 1-based, of the field at the pydantic location `loc` in a YAML/JSON text:
    the key itself where it exists (an unknown key, a bad value), else the nearest enclosing
    mapping or item (a missing key). Parts in `skip` (a union's type tags) are not in the text.
    None if the text does not parse."""
    import yaml

    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError:
        return None
    if node is None:
        return None
    return _walk(node, tuple(loc), skip, node.start_mark)[1]


def _walk(node, loc: tuple, skip: frozenset[str], mark) -> tuple[int, tuple[int, int]]:
    """(parts matched, (line, column)) of the deepest node along `loc`; a part in `skip` is
    tried both as a key and as not in the text (a tag that is also a key: `motion: sine`)."""
    import yaml

    best = (0, (mark.line + 1, mark.column + 1))
    if not loc:
        return best
    part, rest = loc[0], loc[1:]
    if part in skip:
        n, where = _walk(node, rest, skip, mark)
        best = max(best, (n, where), key=lambda b: b[0])
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            if isinstance(k, yaml.ScalarNode) and k.value == str(part):
                n, where = _walk(v, rest, skip, k.start_mark)
                return max(best, (n + 1, where), key=lambda b: b[0])
    elif isinstance(node, yaml.SequenceNode) and isinstance(part, int) and 0 <= part < len(node.value):
        item = node.value[part]
        n, where = _walk(item, rest, skip, item.start_mark)
        return max(best, (n + 1, where), key=lambda b: b[0])
    return best
