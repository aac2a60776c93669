"""A process reads each data file once (issue #18, cold start): the space-weather providers are
parsed once per file, again when the file changes; the potential check reads the field the
default truth uses; and `import validation` does not import the library behind its names."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

from validation.config.scenario import Gravity
from validation.orekit import runtime
from validation.orekit.space_weather import space_weather
from validation.orekit.spec import DensitySpec


def test_a_cssi_file_is_parsed_once_and_again_when_it_changes(tmp_path):
    rt = runtime.start()
    original = next(Path(rt.data_source).rglob("SpaceWeather-All-v1.2.txt"))
    copy = tmp_path / "cssi.txt"
    shutil.copy(original, copy)
    spec = DensitySpec("nrlmsise00", cssi_file=str(copy))
    first = space_weather(spec)
    assert space_weather(DensitySpec("nrlmsise00", cssi_file=str(copy))).equals(first)
    assert not space_weather(DensitySpec("nrlmsise00")).equals(first)  # the data's own file
    st = copy.stat()
    os.utime(copy, ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))  # rewritten, say
    assert not space_weather(spec).equals(first)


def test_the_potential_check_reads_the_default_truth_field():
    # Orekit parses eigen-6s.gfc again for any field larger than the last it read
    assert runtime.CHECK_FIELD == (Gravity().degree, Gravity().order)


def test_import_validation_leaves_the_library_unimported_and_its_names_work():
    code = ("import sys, validation; heavy = [m for m in ('pandas', 'scipy', 'validation.runs') "
            "if m in sys.modules]; from validation import load_scenario, run_scenario, replay, "
            "load_run, metrics; print(heavy, callable(replay), metrics.__name__, "
            "'replay' in dir(validation))")
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                         check=True).stdout.strip()
    assert out == "[] True validation.runs.metrics True"


PRELOAD_CHECK = """
from validation.orekit import runtime
from validation.orekit.space_weather import space_weather
from validation.orekit.spec import DensitySpec
runtime.boot(weather=True)
rt = runtime.start()
import jpype
from org.orekit.models.earth.atmosphere.data import CssiSpaceWeatherData
from org.orekit.time import AbsoluteDate, TimeScalesFactory
preloaded = space_weather(DensitySpec("nrlmsise00"))
left = jpype.JClass("DragvalPreload").takeWeather()
own = CssiSpaceWeatherData(CssiSpaceWeatherData.DEFAULT_SUPPORTED_NAMES)
utc = TimeScalesFactory.getUTC()
start = AbsoluteDate(2014, 2, 11, 0, 0, 0.0, utc)
same = all(
    a.getAp(d)[i] == b.getAp(d)[i] and a.getDailyFlux(d) == b.getDailyFlux(d)
    and a.getAverageFlux(d) == b.getAverageFlux(d)
    for a, b in [(preloaded, own)] for k in range(0, 400 * 86400, 7 * 3600)
    for d in [start.shiftedBy(float(k))] for i in range(7))
print(rt.compiled_helpers, left is None, preloaded.getMinDate().equals(own.getMinDate()),
      preloaded.getMaxDate().equals(own.getMaxDate()), same,
      sorted(k for k in rt.startup_s if k in ("jvm_start", "data_load", "preload_wait")))
"""


def test_the_cssi_weather_read_on_boot_s_java_thread_is_the_one_a_run_gets_and_reads_the_same():
    # a process of its own: boot() starts the JVM, which this test session's has done already
    out = subprocess.run([sys.executable, "-c", PRELOAD_CHECK], capture_output=True, text=True,
                         check=True).stdout.strip().splitlines()[-1]
    assert out == "True True True True True ['data_load', 'jvm_start', 'preload_wait']"


def test_the_checks_before_the_boot_import_no_pandas():
    # the CLI boots the JVM after them (cli._checked): pandas then imports beside Java's data
    # reading, and a bad scenario or --out fails before the JVM starts
    code = ("import sys; from validation.config.scenario import load_scenario; "
            "from validation.runs.size import check_resources; "
            "from validation.runs.folder import check_out, default_out; "
            "print([m for m in ('pandas', 'scipy', 'jpype') if m in sys.modules])")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]"
