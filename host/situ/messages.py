"""Messages for an HMI, rendered from the templates of kb/messages/<language>.ini.

The templates are the only place where message text lives (a designer edits them; no code
changes): for a divergence, the first of its causes (by name) with a template `KIND.CAUSE`, else
`KIND`, else `default`, formatted with the cause's details (tasks/explain.lp, in SI units), the
element and the kind. The value of a field the template names is replaced by its [words] entry
`FIELD.VALUE` (e.g. side.left), if there is one, else shown as it is: a value is never looked up
alone, so an id that spells a word key (a car called `side.left`) stays itself, and the element
(an id, a gap or a lane change) is never looked up at all. A word may name fields itself
(`side.far_left = {lanes_over} lanes to the left`). A
capitalised field name ({Type}) capitalises the value; an unknown field shows as "?". Numbers are
written as the file's [format] says (`decimal`, `thousands`); a format spec may end in `|UNIT` to
convert the SI value for display (`{speed_now:.0f|km/h}`: m/s to km/h; DISPLAY_UNITS). Control and
format characters (bidirectional overrides and isolates, zero-width marks) in the values, which come
from the input, are removed: an id cannot reorder or hide the message's text.
"""

from __future__ import annotations

import configparser
import re
import string
import unicodedata
from pathlib import Path

from .kb import kb_dir


class MessageError(ValueError):
    """A template file is missing or malformed."""


def languages() -> list[str]:
    """The languages the KB has templates for (kb/messages/*.ini)."""
    return sorted(p.stem for p in (kb_dir() / "messages").glob("*.ini"))


# What a format spec's `|UNIT` converts a value to: the factor from the SI unit the details are in
# (tasks/explain.lp: seconds, metres, m/s).
DISPLAY_UNITS = {"km/h": 3.6, "mph": 3600 / 1609.344, "ft": 1 / 0.3048, "ms": 1000.0}


def clean(value: str) -> str:
    """A value from the input as an HMI may show it: without control characters (Unicode Cc) and
    format characters (Cf: the bidirectional embeddings, overrides and isolates U+202A-U+202E,
    U+2066-U+2069, the marks U+200E, U+200F, U+061C, zero-width characters)."""
    return "".join(ch for ch in value if unicodedata.category(ch) not in ("Cc", "Cf"))


class _Formatter(string.Formatter):
    nested = False       # formatting the fields a word names (its words are not expanded again)

    def __init__(self, words: dict[str, str], decimal: str = ".", thousands: str = ","):
        self.words = words
        self.numbers = str.maketrans({".": decimal, ",": thousands})
        self.localised = (decimal, thousands) != (".", ",")

    def get_value(self, key, args, kwargs):
        if isinstance(key, int):
            return "?"
        name = key.lower() if key[:1].isupper() else key
        if name not in kwargs:
            return "?"
        val = kwargs[name]
        if isinstance(val, list):     # several values, e.g. both vehicles of a gap
            return ", ".join(str(self._word(name, v, key, kwargs)) for v in val)
        return self._word(name, val, key, kwargs)

    def _word(self, name: str, val, key: str, fields: dict):
        word = None
        if name != "element" and (isinstance(val, str) or (isinstance(val, int) and not isinstance(val, bool))):
            word = self.words.get(f"{name}.{val}")
        if word is not None:
            # a word may name fields, whose values have words too (one level: a word of such a
            # value is not expanded again)
            val = " ".join(_Nested(self).vformat(word, (), fields).split()) if "{" in word and not self.nested else word
        elif isinstance(val, str):
            val = clean(val)
        if isinstance(val, str) and key[:1].isupper():
            val = val[:1].upper() + val[1:]
        return val

    def format_field(self, value, format_spec):
        spec, _, unit = format_spec.partition("|")
        number = isinstance(value, (int, float)) and not isinstance(value, bool)
        if number and unit in DISPLAY_UNITS:
            value = value * DISPLAY_UNITS[unit]
        try:
            out = super().format_field(value, spec)
        except (ValueError, TypeError):
            return str(value)
        return out.translate(self.numbers) if number and self.localised else out


class _Nested(_Formatter):
    """The fields a word names: formatted as in a template."""
    nested = True

    def __init__(self, outer: _Formatter):
        self.words, self.numbers, self.localised = outer.words, outer.numbers, outer.localised


def _parser(path: Path, error: type[Exception]) -> configparser.ConfigParser:
    parser = configparser.ConfigParser(interpolation=None, delimiters=("=",))
    parser.optionxform = str
    try:
        parser.read(path, encoding="utf-8")
    except configparser.Error as err:
        raise error(f"{path}: {err}") from None
    return parser


def read_templates(path: Path, section: str, error: type[Exception]) -> tuple[dict[str, str], dict[str, str]]:
    """(the [section] templates, the [words]) of a template file (INI, `=` only, keys as written);
    a malformed file or a missing section raises `error` naming the file."""
    parser = _parser(path, error)
    if not parser.has_section(section):
        raise error(f"{path}: no [{section}] section")
    return dict(parser.items(section)), (dict(parser.items("words")) if parser.has_section("words") else {})


# `|UNIT` at the end of a field's format spec, e.g. {speed_now:.0f|km/h}
_UNIT_SPEC = re.compile(r"\{[^{}:]*:[^{}|]*\|([^{}]*)\}")


class Messages:
    """The templates of one language."""

    def __init__(self, language: str = "en", path: str | Path | None = None):
        self.language = language
        self.path = Path(path) if path else kb_dir() / "messages" / f"{language}.ini"
        if not self.path.exists():
            raise MessageError(f"no message templates for language {language!r} ({self.path}); "
                               f"available: {', '.join(languages()) or 'none'}")
        self.templates, self.words = read_templates(self.path, "messages", MessageError)
        parser = _parser(self.path, MessageError)
        number = dict(parser.items("format")) if parser.has_section("format") else {}
        unknown = {k for k in number if k not in ("decimal", "thousands")}
        if unknown:
            raise MessageError(f"{self.path}: [format] has no setting {', '.join(sorted(unknown))} "
                               f"(settings: decimal, thousands)")
        for key, text in {**self.templates, **self.words}.items():
            for unit in _UNIT_SPEC.findall(text):
                if unit not in DISPLAY_UNITS:
                    raise MessageError(f"{self.path}: {key}: no display unit {unit!r} "
                                       f"(units: {', '.join(DISPLAY_UNITS)})")
        self.decimal = number.get("decimal") or "."
        self.thousands = number.get("thousands") or ","
        self._format = _Formatter(self.words, self.decimal, self.thousands)

    def template(self, kind: str, causes: list[dict]) -> tuple[str | None, dict]:
        for cause in causes:
            found = self.templates.get(f"{kind}.{cause.get('kind')}")
            if found is not None:
                return found, cause
        return self.templates.get(kind, self.templates.get("default")), (causes[0] if causes else {})

    def render(self, kind: str, element: str, causes: list[dict]) -> str | None:
        """The message of one divergence (None when no template fits)."""
        template, cause = self.template(kind, causes)
        if template is None:
            return None
        fields = {**{k: v for k, v in cause.items() if k != "kind"}, "kind": kind, "element": element,
                  "cause": cause.get("kind")}
        return " ".join(self._format.vformat(template, (), fields).split())


class ReportWords:
    """What situ's report says in words (kb/messages/<language>.ini, [levels] and [causes]):
    each score level's name and meaning, and a divergence's causes in words that need no KB."""

    def __init__(self, language: str = "en", path: str | Path | None = None):
        self.path = Path(path) if path else kb_dir() / "messages" / f"{language}.ini"
        parser = configparser.ConfigParser(interpolation=None, delimiters=("=",))
        parser.optionxform = str
        try:
            parser.read(self.path, encoding="utf-8")
        except configparser.Error as err:
            raise MessageError(f"{self.path}: {err}") from None

        def section(name: str) -> dict[str, str]:
            return dict(parser.items(name)) if parser.has_section(name) else {}

        self.levels, self.causes, self.words = section("levels"), section("causes"), section("words")
        self._format = _Formatter(self.words)

    def level_name(self, level: str) -> str:
        return self.levels.get(f"{level}.name", level.upper())

    def level(self, level: str, key: str = "") -> str | None:
        """The level's meaning (key ""), or its `blank` / `note` line; None when the file has none."""
        return self.levels.get(f"{level}.{key}" if key else level)

    def cause(self, kind: str, cause: dict) -> str:
        """One cause of a divergence of `kind` in words: its [causes] line (KIND.CAUSE, else
        CAUSE), else its name and details in plain words."""
        name = str(cause.get("kind", ""))
        fields = {k: v for k, v in cause.items() if k != "kind"}
        template = self.causes.get(f"{kind}.{name}", self.causes.get(name))
        if template is not None:
            return " ".join(self._format.vformat(template, (), fields).split())
        details = ", ".join(f"{k.replace('_', ' ')} {self._value(k, v)}" for k, v in fields.items())
        return name.replace("_", " ") + (f" ({details})" if details else "")

    def _value(self, key: str, value) -> str:
        if isinstance(value, list):
            return ", ".join(self._value(key, v) for v in value)
        if isinstance(value, float):
            return f"{value:.1f}"
        return str(self.words.get(f"{key}.{value}", self.words.get(str(value), value)))
