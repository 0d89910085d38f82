import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

# CI is deterministic: hypothesis draws the same examples on every run
settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("ci")
os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"


@pytest.fixture(scope="session")
def shared_dir() -> Path:
    """The project's shared/ folder (docs, data, ccd-queries), beside the checkout."""
    if not SHARED.is_dir():
        pytest.fail(f"shared/ folder not found beside the checkout at {SHARED}")
    return SHARED
