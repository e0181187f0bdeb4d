"""--help with examples and exit codes, help on every option, shell completion."""

import argparse
import shutil
import subprocess
import sys

import pytest

from planner.cli import build_parser
from planner.cli.completion import bash_script, zsh_script

#: The planner's own commands (the service adds serve, worker and keys through an entry point).
PLANNER_COMMANDS = ("ik", "fk", "tensions", "feasibility", "workspace", "rigs", "schema", "compile", "verify", "plot", "cue", "completion")


def _subparsers(parser):
    return next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction)).choices


def vss(*args):
    return subprocess.run([sys.executable, "-m", "planner.cli", *args], capture_output=True, text=True, timeout=120)


def test_top_level_help_has_examples_and_exit_codes():
    p = vss("--help")
    assert p.returncode == 0
    assert "examples:" in p.stdout and "vss compile" in p.stdout and "exit codes: 0 ok, 2 bad input" in p.stdout
    assert "completion" in p.stdout


@pytest.mark.parametrize("name", PLANNER_COMMANDS)
def test_every_command_has_examples_exit_codes_and_help_on_every_option(name):
    sp = _subparsers(build_parser())[name]
    text = sp.format_help()
    assert "examples:" in text and f"vss {name}" in text.split("examples:")[1] and "exit codes:" in text
    for a in sp._actions:
        assert a.help and a.help.strip(), f"vss {name}: {a.option_strings or a.dest} has no help"


def test_bash_completion_completes_commands_options_and_choices(tmp_path):
    script = tmp_path / "vss.bash"
    script.write_text(bash_script(build_parser()))

    def complete(*words):
        cmd = f'source {script}; COMP_WORDS=({" ".join(repr(w) for w in words)}); COMP_CWORD={len(words) - 1}; _vss; ' \
              'printf "%s\\n" "${COMPREPLY[@]}"'
        p = subprocess.run(["bash", "-c", cmd], capture_output=True, text=True, timeout=30, cwd=tmp_path)
        assert p.returncode == 0, p.stderr
        return set(p.stdout.split())

    assert {"compile", "completion"} <= complete("vss", "co")
    assert complete("vss", "ik", "--p") == {"--pose"}
    assert complete("vss", "tensions", "--method", "") == {"particular", "nnls", "lower", "qp"}
    assert {"--rig", "--limits", "--json"} <= complete("vss", "verify", "--")
    assert {"bash", "zsh"} <= complete("vss", "completion", "")
    assert "vss.bash" in complete("vss", "compile", "vss")  # file names for paths


def test_zsh_completion_parses_and_registers(tmp_path):
    if shutil.which("zsh") is None:
        pytest.skip("zsh is not installed")
    script = tmp_path / "_vss"
    script.write_text(zsh_script(build_parser()))
    assert subprocess.run(["zsh", "-n", str(script)], capture_output=True, timeout=30).returncode == 0
    p = subprocess.run(["zsh", "-fc", f"autoload -U compinit && compinit -u -D; source {script}; print -r -- $_comps[vss]"],
                       capture_output=True, text=True, timeout=60)
    assert p.stdout.strip() == "_vss", p.stderr
    text = script.read_text()
    assert all(f"    {name}) _arguments" in text for name in PLANNER_COMMANDS)


def test_completion_command_prints_the_scripts():
    assert "complete -o filenames" in vss("completion", "bash").stdout
    assert vss("completion", "zsh").stdout.startswith("#compdef vss")
