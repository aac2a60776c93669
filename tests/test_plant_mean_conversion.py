"""A truth sample whose mean-element conversion failed (NaN, `runs.plant` docstring) is
converted again from its own position and velocity, to the value the converter gives when it
converges; a converter that cannot converge at its own settings is retried, not trusted."""

import copy

import numpy as np
import pytest
from conftest import BASE_SCENARIO

from validation.config.scenario import Scenario
from validation.orekit.sampling import COLUMNS, mean_circular_orbit

A, U = COLUMNS.index("sma_mean_m"), COLUMNS.index("arglat_mean_rad")


@pytest.fixture(scope="module")
def flown(orekit):
    from validation.config.schedule import AreaProfile
    from validation.runs.plant import FleetTruth

    doc = copy.deepcopy(BASE_SCENARIO)
    doc.update(duration_days=0.1, sample_step_s=600, schedule={"kind": "intervals", "intervals": []})
    doc["fleet"]["count"] = 1
    doc["truth"]["gravity"] = {"degree": 10, "order": 10}
    scenario = Scenario.model_validate(doc)
    truth = FleetTruth(scenario, scenario.truth.density[0], threads=1)
    truth.fly(0.1 * 86400, [AreaProfile(0.0371, (), ())])
    return truth


def test_failed_samples_are_converted_again_to_the_converged_values(flown):
    values = flown.values(0)
    assert np.all(np.isfinite(values[:, [A, U]]))  # none failed here: the reference values
    broken = values.copy()
    broken[[2, 5], A] = np.nan
    broken[5, U] = np.nan
    mu = float(flown.orbits[0].getMu())
    repaired = flown._converted_again(0, broken, mu)
    assert np.all(np.isfinite(repaired[:, [A, U]]))
    # the same theory from the sample's Cartesian state (the sampler converts the integrator's
    # orbit type): round-off apart, the same mean elements
    np.testing.assert_allclose(repaired[:, A], values[:, A], rtol=0, atol=1e-3)
    np.testing.assert_allclose(repaired[:, U], values[:, U], rtol=0, atol=1e-10)
    rows = np.setdiff1d(np.arange(len(values)), [2, 5])
    assert np.array_equal(repaired[rows], values[rows])  # converged samples keep their bits
    assert np.isnan(broken[2, A])  # the input is not modified


def test_a_conversion_that_fails_at_its_own_settings_is_retried_patiently(flown):
    from org.orekit.propagation.conversion.osc2mean import FixedPointConverter

    from validation.runs.plant import _patient_mean

    orbit = flown.orbits[0]
    converter = flown.converters[0]
    hasty = FixedPointConverter(converter.getMeanTheory(), 1e-12, 1, 1.0)  # one iteration
    with pytest.raises(Exception):
        mean_circular_orbit(hasty, orbit)
    expected = mean_circular_orbit(converter, orbit)
    got = _patient_mean(hasty, orbit)
    assert got.getA() == pytest.approx(expected.getA(), abs=1e-3)
    assert got.getAlphaM() == pytest.approx(expected.getAlphaM(), abs=1e-10)
