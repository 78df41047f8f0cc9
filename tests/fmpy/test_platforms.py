"""The FMUs of every platform (`gannet fmu --platforms all`) as fmpy reads them: validation,
the platforms fmpy finds, and a run of the x86_64 Linux library, which is the same file as the
one of the host-only FMUs and gives the same numbers. The other platforms' libraries are run
under wine and qemu-user, and the macOS ones checked as files, by tests/platforms.rs.

Run by scripts/test.sh, which packages the FMUs into GANNET_FMU_DIR/platforms/fmi2 and fmi3.
"""
import os
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu, supported_platforms
from fmpy.validation import validate_fmu

DIR = Path(os.environ["GANNET_FMU_DIR"])
MODELS = ["WaterEntryForce", "SegmentedProjectile"]
FOLDERS = {
    "2": ["linux64", "aarch64-linux", "win64", "darwin64"],
    "3": ["x86_64-linux", "aarch64-linux", "x86_64-windows", "x86_64-darwin", "aarch64-darwin"],
}


def extension(folder):
    # "darwin" holds "win": the Mac first.
    return "dylib" if "darwin" in folder else "dll" if "win" in folder else "so"


def platform_fmu(version, name):
    return str(DIR / "platforms" / f"fmi{version}" / f"{name}.fmu")


def host_fmu(version, name):
    return str(DIR / ("" if version == "2" else "fmi3") / "n2" / f"{name}.fmu")


@pytest.mark.parametrize("version", ["2", "3"])
@pytest.mark.parametrize("name", MODELS)
def test_every_platform_validates_and_lists_only_binaries_it_has(version, name):
    path = platform_fmu(version, name)
    assert validate_fmu(path) == []
    md = read_model_description(path)
    assert md.fmiVersion == f"{version}.0"
    assert set(supported_platforms(path)) == {"linux64", "win64", "darwin64"}
    with zipfile.ZipFile(path) as z:
        binaries = sorted(n for n in z.namelist() if n.startswith("binaries/"))
    # One library a folder, named after the model identifier the description gives both
    # interfaces, and no other binary.
    for interface in (md.modelExchange, md.coSimulation):
        assert interface.modelIdentifier == name
    want = sorted(f"binaries/{f}/{name}.{extension(f)}" for f in FOLDERS[version])
    assert binaries == want


@pytest.mark.parametrize("version", ["2", "3"])
def test_the_linux_library_is_the_host_only_fmus_and_runs_alike(version):
    name = "SegmentedProjectile"
    folder = FOLDERS[version][0]
    member = f"binaries/{folder}/{name}.so"
    with zipfile.ZipFile(platform_fmu(version, name)) as a, zipfile.ZipFile(host_fmu(version, name)) as b:
        assert a.read(member) == b.read(member)
    runs = [
        simulate_fmu(p, fmi_type="CoSimulation", stop_time=0.02, output_interval=1e-4, output=["C_body"])
        for p in (platform_fmu(version, name), host_fmu(version, name))
    ]
    assert np.array_equal(runs[0]["C_body"], runs[1]["C_body"])
    # The firm spring's first peak at 3.1 m/s is about 1.818 (docs/fmu.md).
    assert abs(runs[0]["C_body"].max() - 1.818) < 0.01
