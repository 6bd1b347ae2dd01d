"""Shared fixtures: the corpus of real decks and the example decks."""
from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def corpus_dir() -> Path | None:
    env = os.environ.get("RIGKIT_CORPUS")
    path = Path(env) if env else ROOT.parent / "shared" / "corpus"
    return path if path.is_dir() else None


@pytest.fixture
def corpus() -> Path:
    path = corpus_dir()
    if path is None:
        if os.environ.get("RIGKIT_REQUIRE_CORPUS") == "1":
            pytest.fail("corpus folder missing and RIGKIT_REQUIRE_CORPUS=1")
        pytest.skip("corpus of real decks not found (set RIGKIT_CORPUS)")
    return path


@pytest.fixture
def example_deck() -> Path:
    return ROOT / "examples" / "decks" / "plate_on_springs" / "main.k"


@pytest.fixture(scope="module")
def reference() -> Path:
    """The report's reference sheets (../shared/reference, or RIGKIT_REFERENCE)."""
    path = Path(os.environ.get("RIGKIT_REFERENCE", ROOT.parent / "shared" / "reference"))
    if not (path / "vehicles.json").is_file():
        # The sheets are the tests' published numbers: without them the
        # tests cannot run, and they fail rather than pass unseen.
        pytest.fail(f"reference sheets not found at {path} (set RIGKIT_REFERENCE)")
    return path
