"""Shared fixtures of the Python module's tests (pytest; registered in ctest by
tests/python/tests.cmake). The module is imported from PYTHONPATH (the build tree's python/);
VERNACOPTER_TOOL is the `vernacopter` program whose answers the module's are checked against."""
import json
import os
import subprocess
import sys

import pytest

import vernacopter as vc

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(SOURCE, "tests", "agent"))  # fake_openai


def run_tool(*args, stdin=None, env=None):
    """Runs the CLI; returns (exit code, stdout, stderr)."""
    tool = os.environ.get("VERNACOPTER_TOOL")
    if not tool:
        pytest.skip("VERNACOPTER_TOOL is not set (ctest sets it)")
    p = subprocess.run([tool, *args], input=stdin, capture_output=True, text=True, timeout=300,
                       env=env)
    return p.returncode, p.stdout, p.stderr


def tool_json(*args, expect=None):
    """The CLI's --json answer, checking its exit code when `expect` is given."""
    rc, out, err = run_tool(*args, "--json")
    if expect is not None:
        assert rc == expect, (rc, out, err)
    return json.loads(out.strip().splitlines()[-1])


@pytest.fixture(scope="session")
def reach_avoid():
    return vc.load_scenario("reach_avoid")


@pytest.fixture(scope="session")
def treasure_hunt():
    return vc.load_scenario("treasure_hunt")
