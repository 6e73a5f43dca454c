"""``graspling config``: the experiment's config file, its reference and its check.

``graspling config`` prints the complete default config (every key, as a config file);
``graspling config FILE`` checks FILE and prints it complete (the keys it leaves out at their
defaults), or fails naming the first bad key; ``graspling config --reference`` prints every
key with its default, unit, range and meaning (docs/config-reference.md is this text). All
three come from the one config schema the library reads and checks files with.
"""

from __future__ import annotations

import argparse
import sys

from . import _graspling as g


def _cmd_config(args: argparse.Namespace) -> int:
    if args.reference:
        if args.file:
            raise g.ConfigError("config: --reference takes no FILE")
        sys.stdout.write(g.experiment.config_reference())
        return 0
    config = (
        g.experiment.ExperimentConfig.load(args.file)
        if args.file
        else g.experiment.ExperimentConfig()
    )
    sys.stdout.write(config.to_json())
    return 0


def add_parser(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Registers ``graspling config`` on the CLI's subparsers."""
    c = subparsers.add_parser(
        "config",
        help="print the default config, check a config file, or print the config reference",
        description=__doc__,
    )
    c.add_argument("file", nargs="?", help="a config file to check and print complete")
    c.add_argument(
        "--reference",
        action="store_true",
        help="print every key with its default, unit, range and meaning (Markdown)",
    )
    c.set_defaults(func=_cmd_config)
