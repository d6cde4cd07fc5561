"""Python keywords to the option texts ptvr's table parses (src/scene/OptionTable.cpp).

Nothing here lists an option: the keywords, their help and the renderer parameters are
read from the C++ table and declarations, so a new option or parameter reaches Python
with no code here.
"""
import numbers
import os

from . import _ptvr


def options():
    """{keyword: (group, help, type, default)} for every option render() and read() accept,
    then each renderer parameter as {keyword: ("renderer NAME", description, values, default)}."""
    out = {}
    for key, group, help_text, flag, type_name, default in _ptvr._option_table():
        out[key] = (group, help_text, "flag" if flag else type_name, default)
    for renderer, (_, _, params) in _ptvr._renderer_table().items():
        for key, values, default, description in params:
            out.setdefault(key, ("renderer " + renderer, description, "|".join(values), default))
    return out


def renderers():
    """{name: {"description", "default_sorter", "params": {keyword: (values, default, description)}}}."""
    return {name: {"description": d, "default_sorter": s,
                   "params": {k: (v, dflt, desc) for k, v, dflt, desc in params}}
            for name, (d, s, params) in _ptvr._renderer_table().items()}


def _number(value):
    if isinstance(value, bool):
        raise TypeError("a bool where a number is expected")
    if isinstance(value, numbers.Integral):
        return str(int(value))
    return repr(float(value))  # the shortest text that reads back to the same double


def _text(key, value):
    if isinstance(value, bool):
        return "on" if value else "off"
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    if isinstance(value, numbers.Number):
        return _number(value)
    if key == "iso":
        return _iso_text(value)
    try:
        items = list(value)
    except TypeError:
        raise TypeError(f"{key}=: cannot use a {type(value).__name__} ({value!r})") from None
    return ",".join(_number(v) for v in items)


def _iso_text(value):
    """iso=[0.3, (0.7, "orange", 0.5), (0.5, "#ff0000")] as --iso text."""
    parts = []
    for item in value:
        if isinstance(item, (tuple, list)):
            fields = [_number(item[0])] + [str(f) if isinstance(f, str) else _number(f) for f in item[1:]]
            parts.append(":".join(fields))
        else:
            parts.append(_number(item))
    return ",".join(parts)


def option_texts(kwargs):
    """{keyword: text} for the C++ side; None values are left out (the default stands)."""
    return {key: _text(key, value) for key, value in kwargs.items() if value is not None}
