"""Messages for an HMI, rendered from the templates of kb/messages/<language>.ini.

The templates are the only place where message text lives (a designer edits them; no code
changes): for a divergence, the first of its causes (by name) with a template `KIND.CAUSE`, else
`KIND`, else `default`, formatted with the cause's details (tasks/explain.lp, in SI units), the
element and the kind. Values with a [words] entry (`FIELD.VALUE` or `VALUE`) are replaced by it;
a capitalised field name ({Type}) capitalises the value; an unknown field shows as "?".
"""

from __future__ import annotations

import configparser
import string
from pathlib import Path

from .kb import kb_dir


class MessageError(ValueError):
    """A template file is missing or malformed."""


def languages() -> list[str]:
    """The languages the KB has templates for (kb/messages/*.ini)."""
    return sorted(p.stem for p in (kb_dir() / "messages").glob("*.ini"))


class _Formatter(string.Formatter):
    def __init__(self, words: dict[str, str]):
        self.words = words

    def get_value(self, key, args, kwargs):
        if isinstance(key, int):
            return "?"
        name = key.lower() if key[:1].isupper() else key
        if name not in kwargs:
            return "?"
        val = kwargs[name]
        if isinstance(val, list):     # several values, e.g. both vehicles of a gap
            return ", ".join(str(self._word(name, v, key)) for v in val)
        return self._word(name, val, key)

    def _word(self, name: str, val, key: str):
        if isinstance(val, str):
            val = self.words.get(f"{name}.{val}", self.words.get(val, val))
            if key[:1].isupper():
                val = val[:1].upper() + val[1:]
        return val

    def format_field(self, value, format_spec):
        try:
            return super().format_field(value, format_spec)
        except (ValueError, TypeError):
            return str(value)


def read_templates(path: Path, section: str, error: type[Exception]) -> tuple[dict[str, str], dict[str, str]]:
    """(the [section] templates, the [words]) of a template file (INI, `=` only, keys as written);
    a malformed file or a missing section raises `error` naming the file."""
    parser = configparser.ConfigParser(interpolation=None, delimiters=("=",))
    parser.optionxform = str
    try:
        parser.read(path, encoding="utf-8")
    except configparser.Error as err:
        raise error(f"{path}: {err}") from None
    if not parser.has_section(section):
        raise error(f"{path}: no [{section}] section")
    return dict(parser.items(section)), (dict(parser.items("words")) if parser.has_section("words") else {})


class Messages:
    """The templates of one language."""

    def __init__(self, language: str = "en", path: str | Path | None = None):
        self.language = language
        self.path = Path(path) if path else kb_dir() / "messages" / f"{language}.ini"
        if not self.path.exists():
            raise MessageError(f"no message templates for language {language!r} ({self.path}); "
                               f"available: {', '.join(languages()) or 'none'}")
        self.templates, self.words = read_templates(self.path, "messages", MessageError)
        self._format = _Formatter(self.words)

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
