"""Prints docs/cli.md: every `graspling` subcommand with its one-line help, its usage, its
description and its options, read from the command line's own argparse parser.

    python3 scripts/gen_cli_doc.py > docs/cli.md

tests/python/test_docs.py fails while docs/cli.md differs from this script's output.
"""

from __future__ import annotations

import argparse
import inspect
import os
import sys

HEADER = """\
# The command line: `graspling`

Generated from the command line's own parser by `python3 scripts/gen_cli_doc.py >
docs/cli.md`; a test fails while this file is out of date. `graspling SUBCOMMAND --help`
prints the same text. The experiment's config keys, which `--config` files and `study --set`
name, are in docs/config-reference.md.
"""

WIDTH = "100"  # the usage lines' width, whatever the terminal


def _subcommands(parser: argparse.ArgumentParser):
    """(name, one-line help, parser) of each subcommand of `parser`, in the order added."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            helps = {a.dest: a.help or "" for a in action._choices_actions}
            for name, sub in action.choices.items():
                yield name, helps.get(name, ""), sub


def _cell(text: str) -> str:
    return " ".join(text.split()).replace("|", "\\|")


def _option_rows(parser: argparse.ArgumentParser) -> list[str]:
    formatter = parser._get_formatter()
    rows = []
    for action in parser._actions:
        if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
            continue
        if action.help == argparse.SUPPRESS:  # hidden options stay hidden
            continue
        if action.option_strings:
            name = ", ".join(action.option_strings)
            if action.nargs != 0:
                name += " " + formatter._format_args(
                    action, formatter._get_default_metavar_for_optional(action)
                )
        else:
            name = action.metavar or action.dest
        text = formatter._expand_help(action) if action.help else ""
        rows.append(f"| `{_cell(name)}` | {_cell(text)} |")
    return rows


def _section(path: str, summary: str, parser: argparse.ArgumentParser, level: int) -> list[str]:
    out = [f"{'#' * level} `{path}`", ""]
    if summary:
        out += [summary[0].upper() + summary[1:] + ("" if summary.endswith(".") else "."), ""]
    usage = parser.format_usage().strip()
    if usage.startswith("usage: "):  # and the continuation lines' indent under it
        usage = "\n".join(
            line[len("usage: ") :] if i and line.startswith(" " * 7) else line
            for i, line in enumerate(usage[len("usage: ") :].splitlines())
        )
    out += ["```", usage, "```", ""]
    if parser.description:
        out += [inspect.cleandoc(parser.description), ""]
    rows = _option_rows(parser)
    if rows:
        out += ["| option | meaning |", "|---|---|", *rows, ""]
    for name, text, sub in _subcommands(parser):
        out += _section(f"{path} {name}", text, sub, level + 1)
    return out


def generate() -> str:
    """The whole of docs/cli.md."""
    os.environ["COLUMNS"] = WIDTH  # argparse wraps usage lines at the terminal's width
    from graspling.cli import build_parser

    parser = build_parser()
    lines = [HEADER, "| subcommand | what it does |", "|---|---|"]
    subs = list(_subcommands(parser))
    for name, text, _ in subs:
        lines.append(f"| [`{name}`](#graspling-{name.replace(' ', '-')}) | {_cell(text)} |")
    lines.append("")
    for name, text, sub in subs:
        lines += _section(f"graspling {name}", text, sub, 2)
    return "\n".join(lines).rstrip() + "\n"


if __name__ == "__main__":
    sys.stdout.write(generate())
