"""Shared paths of the package's tests: the repository's committed fixtures, robots and runs."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def root() -> Path:
    return ROOT
