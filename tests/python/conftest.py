# SPDX-License-Identifier: BSD-3-Clause
"""Shared fixtures: the built CLI (TWINMCS_CLI) and the paper's scenarios."""
import os
import subprocess

import pytest

import twinmcs


@pytest.fixture(scope="session")
def cli():
    """Runs the built command-line tool; returns the CompletedProcess (text output)."""
    path = os.environ.get("TWINMCS_CLI")
    if not path or not os.path.isfile(path):
        pytest.fail("TWINMCS_CLI does not name the built twinmcs executable (run the tests through ctest)")

    def run(*args, stdin=None):
        return subprocess.run([path, *args], input=stdin, capture_output=True, text=True, check=False)

    return run


@pytest.fixture(scope="session")
def paper_static():
    return twinmcs.load_scenario("scenarios/paper-static-10.yaml")


@pytest.fixture(scope="session")
def paper_dynamic():
    return twinmcs.load_scenario("scenarios/paper-dynamic-10.yaml")
