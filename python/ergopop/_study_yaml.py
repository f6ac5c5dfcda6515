"""A study given as a Python dict, written as the YAML text the study parser reads (studies/SCHEMA.md).

Keys become plain keys, strings double-quoted (JSON's escapes are YAML's), numbers their shortest
round-trip form, mappings and lists in block style, so that every value is on its own line and the
parser's file:line:col messages point at one line of the returned text.
"""

import math
import json
import numbers


def _scalar(value, path):
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        number = float(value)
        if not math.isfinite(number):
            raise TypeError(f"{path}: {number} is not a finite number")
        return repr(number)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    raise TypeError(f"{path}: {type(value).__name__} is not a study value (dict, list, str, number, bool)")


def _lines(value, indent, path, out):
    pad = " " * indent
    if isinstance(value, dict):
        for key, item in value.items():
            if not isinstance(key, str):
                raise TypeError(f"{path}: the key {key!r} is not a string")
            where = f"{path}.{key}" if path else key
            if isinstance(item, (dict, list, tuple)) and len(item) > 0:
                out.append(f"{pad}{key}:")
                _lines(item, indent + 2, where, out)
            else:
                out.append(f"{pad}{key}: {_empty_or_scalar(item, where)}")
        return
    for index, item in enumerate(value):
        where = f"{path}[{index}]"
        if isinstance(item, (dict, list, tuple)) and len(item) > 0:
            nested = []
            _lines(item, indent + 2, where, nested)
            out.append(f"{pad}- {nested[0][indent + 2:]}")
            out.extend(nested[1:])
        else:
            out.append(f"{pad}- {_empty_or_scalar(item, where)}")


def _empty_or_scalar(value, path):
    if isinstance(value, dict):
        return "{}"
    if isinstance(value, (list, tuple)):
        return "[]"
    return _scalar(value, path)


def study_yaml(study):
    """The YAML text of a study dict (TypeError for a value YAML cannot carry)."""
    if not isinstance(study, dict):
        raise TypeError(f"a study is a dict, not {type(study).__name__}")
    out = []
    _lines(study, 0, "", out)
    return "\n".join(out) + "\n"
