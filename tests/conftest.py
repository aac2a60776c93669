import copy
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def orekit():
    from validation.orekit import runtime

    return runtime.start()


BASE_SCENARIO = {
    "name": "tiny",
    "epoch": "2014-02-11T00:00:00Z",
    "duration_days": 1,
    "sample_step_s": 300,
    "fleet": {"count": 2, "orbit": {"altitude_km": 400, "inclination_deg": 51.6}},
    "schedule": {"kind": "intervals", "intervals": [
        {"satellite": 0, "start_utc": "2014-02-11T03:00:00Z", "end_utc": "2014-02-11T09:00:00Z"}]},
    "truth": {"density": {"mode": "constant"}},
    "execution": {"threads": 2},
}


@pytest.fixture
def scenario_doc():
    return copy.deepcopy(BASE_SCENARIO)
