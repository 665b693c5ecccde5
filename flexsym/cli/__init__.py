"""Command-line interface: ``flexsym <subcommand>``, one module per subcommand.

The CLI only parses arguments and formats output; the work is done by the
library.  Bad input exits with status 2 and a one-line message (no traceback).
"""
from __future__ import annotations

import argparse
import importlib
import os
import re
import sys
from typing import Sequence

from ._common import CliError

__all__ = ["main"]

SUBCOMMANDS = ("modes", "structure", "zeros", "loci", "leadlag", "minimax", "placement", "study",
               "robust", "reproduce")
"""Modules ``flexsym.cli.<name>`` whose ``register(subparsers)`` adds a subcommand."""


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error (no usage block): ``flexsym zeros: error: …``, exit 2."""

    def error(self, message: str):  # noqa: D102 - argparse's hook
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """The parser of every subcommand; of the one subcommand ``argv`` starts with, if it does.

    Only that subcommand's module is imported then (start-up time): its parse, its
    errors and its ``--help`` are those of the full parser, since a subcommand's parser
    does not depend on the others.  Anything else (no subcommand, an option or an unknown
    name first) gets the full parser and its usage, help and errors.
    """
    p = _Parser(prog="flexsym", description=(
        "Rebuild and check the dissertation 'Robust Control of Flexible Structures'."))
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    names = [argv[0]] if argv and argv[0] in SUBCOMMANDS else SUBCOMMANDS
    for name in names:
        importlib.import_module(f"flexsym.cli.{name}").register(sub)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``flexsym`` console script."""
    from ..errors import FlexsymError

    argv = list(sys.argv[1:] if argv is None else argv)
    parser = _parser(argv)
    args = parser.parse_args(_join_negative_values(parser, argv))
    try:
        return args.func(args)
    except (CliError, ValueError, TypeError, OverflowError, FlexsymError) as exc:
        print(f"flexsym {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"flexsym {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader went away (e.g. `| head`): stop quietly
        _silence_stdout()
        return 0


_NUMBER_LIST = re.compile(r"^-\s*[\d.]")


def _join_negative_values(parser: argparse.ArgumentParser, argv: list[str]) -> list[str]:
    """``--eigenvalues -1,-2`` → ``--eigenvalues=-1,-2``.

    argparse takes a value that starts with ``-`` for an option unless it is a
    plain negative number, so a list of negative numbers (the help's own
    examples) needed ``=``; a value-taking option followed by such a list is
    joined to it.
    """
    takes_value = set()
    for action in parser._actions:  # subparsers: collect their options too
        for sub in (getattr(action, "choices", None) or {}).values():
            if isinstance(sub, argparse.ArgumentParser):
                takes_value |= {o for a in sub._actions for o in a.option_strings
                                if a.nargs is None and a.const is None and a.option_strings}
    out, k = [], 0
    while k < len(argv):
        tok = argv[k]
        if tok in takes_value and k + 1 < len(argv) and _NUMBER_LIST.match(argv[k + 1]):
            out.append(f"{tok}={argv[k + 1]}")
            k += 2
            continue
        out.append(tok)
        k += 1
    return out


def _silence_stdout() -> None:
    """Point stdout at /dev/null so the interpreter's final flush does not fail again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):  # stdout without a file descriptor (captured in tests)
        pass
